//! How the CLI fails: the one place that maps an error's kind to an exit code, and the
//! printing of results.

use graspkit::ErrorKind;
use serde::Serialize;
use std::fmt;

/// A failed command: an application error, or a misuse of the command line that clap
/// cannot see (a flag that needs another).
#[derive(Debug)]
pub enum CliError {
    App(graspkit::Error),
    Usage(String),
}

impl From<graspkit::Error> for CliError {
    fn from(e: graspkit::Error) -> Self {
        CliError::App(e)
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::App(e) => write!(f, "{e}"),
            CliError::Usage(m) => f.write_str(m),
        }
    }
}

/// Exit codes: 0 success, 2 bad input or usage (the message says what and where), 1 a
/// failure the user could not have prevented.
pub fn exit_code(e: &CliError) -> i32 {
    match e {
        CliError::Usage(_) => 2,
        CliError::App(e) => match e.kind() {
            ErrorKind::BadInput | ErrorKind::NotFound | ErrorKind::CorruptData => 2,
            ErrorKind::Io | ErrorKind::Internal => 1,
        },
    }
}

/// A misuse of the command line.
pub fn usage(msg: impl Into<String>) -> CliError {
    CliError::Usage(msg.into())
}

pub type CliResult<T = ()> = Result<T, CliError>;

/// Prints a report as pretty JSON on stdout.
pub fn print_json<T: Serialize>(value: &T) -> CliResult {
    let mut s = serde_json::to_string_pretty(value)
        .map_err(|e| graspkit::Error::from_source(ErrorKind::Internal, e))?;
    s.push('\n');
    emit(&s)
}

/// Prints a report: as pretty JSON with `json`, else its text form; a closed pipe ends
/// the output quietly (see [`emit`]).
pub fn print_report<T: Serialize + std::fmt::Display>(json: bool, report: &T) -> CliResult {
    if json {
        print_json(report)
    } else {
        emit(&report.to_string())
    }
}

/// Writes results to stdout. A closed pipe (`graspkit … | head`) ends the output quietly
/// instead of panicking as `println!` would.
pub fn emit(text: &str) -> CliResult {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => {
            Err(graspkit::Error::new(ErrorKind::Io, format!("cannot write to stdout: {e}")).into())
        }
    }
}

/// Prints each warning on stderr.
pub fn warn_all(warnings: &[String]) {
    for w in warnings {
        eprintln!("warning: {w}");
    }
}
