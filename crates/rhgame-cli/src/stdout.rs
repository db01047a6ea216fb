//! Printing on stdout without panicking when its reader has gone.
//!
//! `rhgame run ... | head -1` closes the pipe after one line; `println!`
//! would then panic on the broken pipe. Every command prints through
//! [`outln!`] and [`out!`] instead, which return an error: [`Closed`] when
//! the reader has gone, which `main` turns into a quiet exit with status 0
//! (the command stops at the first line it cannot print; files it wrote
//! before stay), or the I/O error of any other failed write (status 1).

use std::fmt;
use std::io::{ErrorKind, Write};

/// Stdout was closed by its reader (a broken pipe): nobody reads what the
/// command would print, so it stops without a message.
#[derive(Debug)]
pub struct Closed;

impl fmt::Display for Closed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("stdout was closed by its reader")
    }
}

impl std::error::Error for Closed {}

/// Writes `args` on stdout and flushes it, so a closed pipe is noticed at
/// the line that could not be printed.
///
/// # Errors
/// [`Closed`] on a broken pipe, the I/O error of any other failed write.
pub fn print(args: fmt::Arguments<'_>) -> anyhow::Result<()> {
    let mut stdout = std::io::stdout().lock();
    match stdout.write_fmt(args).and_then(|()| stdout.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Err(Closed.into()),
        Err(e) => Err(anyhow::Error::new(e).context("cannot write to stdout")),
    }
}

/// `print!` that returns an error instead of panicking ([`print`]).
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::stdout::print(format_args!($($arg)*))
    };
}

/// `println!` that returns an error instead of panicking ([`print`]).
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::stdout::print(format_args!("{}\n", format_args!($($arg)*)))
    };
}

pub(crate) use {out, outln};
