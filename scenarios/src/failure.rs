//! Why a command failed, and so the program's exit status.

/// Why a command failed, and so its exit status.
#[derive(Debug)]
pub enum Failure {
    /// The user's input is wrong (scene, arguments, output location): exit 2.
    User(String),
    /// The run's numbers went bad: exit 3.
    Numerical(String),
}

impl Failure {
    pub fn exit_code(&self) -> u8 {
        match self {
            Failure::User(_) => 2,
            Failure::Numerical(_) => 3,
        }
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::User(m) | Failure::Numerical(m) => f.write_str(m),
        }
    }
}
