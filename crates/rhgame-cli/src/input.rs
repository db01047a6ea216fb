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

/// A memory size given on the command line (`4GiB`, `512MiB`, ...).
pub fn parse_size(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let split = t.find(|c: char| !(c.is_ascii_digit() || c == '.')).unwrap_or(t.len());
    let (number, unit) = t.split_at(split);
    let factor: f64 = match unit.trim().to_ascii_lowercase().as_str() {
        "" | "b" => 1.0,
        "kib" => 1024.0,
        "mib" => 1024.0 * 1024.0,
        "gib" => 1024.0 * 1024.0 * 1024.0,
        "tib" => 1024.0 * 1024.0 * 1024.0 * 1024.0,
        _ => return Err(format!("`{text}` is not a size such as 4GiB or 512MiB")),
    };
    let value: f64 = number.parse().map_err(|_| format!("`{text}` is not a size such as 4GiB or 512MiB"))?;
    let bytes = value * factor;
    if !(1024.0 * 1024.0..1.8e19).contains(&bytes) {
        return Err(format!("`{text}` must be at least 1MiB"));
    }
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "checked range")]
    Ok(bytes as u64)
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
