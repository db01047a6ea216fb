//! The `rhgame` command line (stub).
fn main() {}
