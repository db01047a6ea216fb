//! What the command line reads from its user besides scenario and sweep
//! files: the node budgets and memory sizes given as flags, and
//! [`InputError`], the bad input the binary detects itself (exit status 2,
//! as for a bad scenario file).

/// A node budget given on the command line: a whole number >= 1, also
/// written like `1e9`.
pub fn parse_budget(text: &str) -> Result<u64, String> {
    let value: f64 = text.parse().map_err(|_| format!("`{text}` is not a number of nodes"))?;
    if !(value >= 1.0 && value.fract() == 0.0 && value < 1.8e19) {
        return Err(format!("`{text}` must be a whole number of nodes >= 1"));
    }
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "checked whole number in range")]
    Ok(value as u64)
}

/// A memory size given on the command line, read as scenario files read
/// `game.max_memory` (`4GiB`, `512MiB`, `2GB`, ...), and at least as large.
pub fn parse_memory(text: &str) -> Result<u64, String> {
    use rhgame::input::{format_byte_size, parse_byte_size};
    use rhgame::scenario::MIN_MAX_MEMORY;
    let bytes = parse_byte_size(text).map_err(|reason| format!("`--max-memory` {reason}"))?;
    if bytes < MIN_MAX_MEMORY {
        return Err(format!(
            "`--max-memory` must be at least {} ({MIN_MAX_MEMORY} bytes), found \"{text}\"",
            format_byte_size(MIN_MAX_MEMORY)
        ));
    }
    Ok(bytes)
}

/// Bad input detected by the binary itself (exit status 2).
#[derive(Debug)]
pub struct InputError(pub String);

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

/// Parses `--gap`: a number with 0 <= gap < 1 (game.gap).
pub fn parse_gap(text: &str) -> Result<f64, String> {
    let value: f64 = text.parse().map_err(|_| format!("`--gap` (game.gap) `{text}` is not a number"))?;
    if !(0.0..1.0).contains(&value) {
        return Err(format!("`--gap` (game.gap) must be >= 0 and < 1, found {text}"));
    }
    Ok(value + 0.0)
}

/// Parses `--time-limit`: seconds per game, a number > 0 (game.time_limit).
pub fn parse_time_limit(text: &str) -> Result<f64, String> {
    let value: f64 = text.parse().map_err(|_| format!("`--time-limit` (game.time_limit) `{text}` is not a number"))?;
    if !(value > 0.0 && value.is_finite()) {
        return Err(format!("`--time-limit` (game.time_limit) must be a number of seconds > 0, found {text}"));
    }
    Ok(value)
}

/// Parses `--node-limit`: nodes per game, a whole number >= 1
/// (game.node_limit).
pub fn parse_node_limit(text: &str) -> Result<u64, String> {
    parse_budget(text).map_err(|reason| format!("`--node-limit` (game.node_limit): {reason}"))
}
