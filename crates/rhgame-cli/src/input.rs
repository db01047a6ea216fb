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

/// Parses `--network-steps`: steps k separated by commas (`0,10,19`), each
/// a whole number, at least one and at most
/// [`rhgame_plot::MAX_NETWORK_PANELS`] once repeats are dropped (the first
/// of each is kept, in the order given). That each is a step of the run is
/// checked against the scenario ([`check_steps`]).
pub fn parse_steps(text: &str) -> Result<StepList, String> {
    let mut steps: Vec<usize> = Vec::new();
    for item in text.split(',') {
        let item = item.trim();
        if item.is_empty() {
            return Err(format!("`--network-steps` \"{text}\" has an empty item; give steps like 0,10,19"));
        }
        let k = item
            .parse::<usize>()
            .map_err(|_| format!("`--network-steps`: \"{item}\" is not a step (a whole number k >= 0)"))?;
        if !steps.contains(&k) {
            steps.push(k);
        }
    }
    if steps.len() > rhgame_plot::MAX_NETWORK_PANELS {
        return Err(format!(
            "`--network-steps` names {} steps; the network is drawn at {} at most",
            steps.len(),
            rhgame_plot::MAX_NETWORK_PANELS
        ));
    }
    Ok(StepList(steps))
}

/// Steps k given on the command line, as [`parse_steps`] reads them (one
/// value to clap, not one per step).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StepList(pub Vec<usize>);

/// The steps to draw the network at: `given` (from [`parse_steps`]), each
/// checked to be a step 0..K-1 of a run of `steps` = K steps, or by
/// default the first, middle and last step (0, floor(K/2), K-1, without
/// repeats).
///
/// # Errors
/// An [`InputError`] naming `--network-steps` for a step >= K.
pub fn check_steps(given: Option<&[usize]>, steps: usize) -> Result<Vec<usize>, InputError> {
    let last = steps.saturating_sub(1);
    let Some(given) = given else { return Ok(rhgame_plot::default_network_steps(steps)) };
    match given.iter().find(|&&k| k > last) {
        Some(k) => Err(InputError(format!(
            "`--network-steps`: step {k} is not in the run, whose steps are 0 to {last} (K = {steps}); give steps \
             from 0 to {last}"
        ))),
        None => Ok(given.to_vec()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn network_steps_are_listed_once_each_and_checked_against_k() {
        assert_eq!(parse_steps("0, 10,19,10"), Ok(StepList(vec![0, 10, 19])));
        for bad in ["", "1,,2", "-1", "2.5", "x", "1,2,"] {
            assert!(parse_steps(bad).unwrap_err().contains("`--network-steps`"), "{bad}");
        }
        assert!(parse_steps(&(0..13).map(|k| k.to_string()).collect::<Vec<_>>().join(",")).is_err());
        assert_eq!(check_steps(None, 20).unwrap(), [0, 10, 19]);
        assert_eq!(check_steps(None, 1).unwrap(), [0]);
        assert_eq!(check_steps(None, 2).unwrap(), [0, 1]);
        assert_eq!(check_steps(None, 3).unwrap(), [0, 1, 2]);
        assert_eq!(check_steps(Some(&[4, 2]), 5).unwrap(), [4, 2]);
        let e = check_steps(Some(&[0, 5]), 5).unwrap_err().0;
        assert!(e.contains("`--network-steps`") && e.contains("step 5") && e.contains("0 to 4"), "{e}");
    }
}
