//! The two kinds of failure the CLI reports, and their exit codes.

use std::fmt;

/// `Input` (exit 2): the user's file, flag or data is wrong and the message says how.
/// `Internal` (exit 1): something failed that the user could not have prevented.
pub enum CliError {
    Input(anyhow::Error),
    Internal(anyhow::Error),
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Input(e) | CliError::Internal(e) => {
                if f.alternate() {
                    write!(f, "{e:#}")
                } else {
                    write!(f, "{e}")
                }
            }
        }
    }
}

impl From<graspkit_geometry::MeshError> for CliError {
    fn from(e: graspkit_geometry::MeshError) -> Self {
        CliError::Input(e.into())
    }
}

/// Shorthand for a bad-input error with a message.
pub fn input(msg: impl fmt::Display) -> CliError {
    CliError::Input(anyhow::anyhow!("{msg}"))
}

pub type CliResult<T = ()> = Result<T, CliError>;

/// Prints a value as pretty JSON on stdout.
pub fn print_json(value: &serde_json::Value) -> CliResult {
    let mut s = serde_json::to_string_pretty(value).map_err(|e| CliError::Internal(e.into()))?;
    s.push('\n');
    emit(&s)
}

/// Writes results to stdout. A closed pipe (`graspkit … | head`) ends the output quietly
/// instead of panicking as `println!` would.
pub fn emit(text: &str) -> CliResult {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(CliError::Internal(anyhow::anyhow!(
            "cannot write to stdout: {e}"
        ))),
    }
}
