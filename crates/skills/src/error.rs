//! Errors of the skill reader and player. A bad file is always reported with the file, the
//! line and column (1-based) and what was expected; nothing is half-loaded.

use std::fmt;

/// Where in which file a problem is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The path (or the name given to `from_str`).
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column (in characters).
    pub column: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.column)
    }
}

/// What kind of problem a bad skill file has (skill-formats.md section 3), so callers and
/// tests can tell them apart without matching on message text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SkillErrorKind {
    /// Not well-formed XML.
    Malformed,
    /// The root's `type` names no behaviour type this crate knows.
    UnknownType,
    /// An entity reference with no declaration (and not a shipped joint-name entity).
    UndeclaredEntity,
    /// A joint id outside the ids of the robot type.
    BadJoint,
    /// A value that should be a number is not.
    NotANumber,
    /// A CPG pattern line without exactly `id: amplitude period phase offset;`.
    PatternFields,
    /// A required element or attribute is missing, or an unexpected one is present.
    Structure,
    /// The file could not be read at all.
    Io,
    /// A cap of [`crate::Limits`] was reached (file size, element or attribute count,
    /// entity expansion budget, slot count, number length, ...): the message names the limit.
    Limit,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SkillError {
    /// A problem at a place in a file.
    #[error("{location}: {message}")]
    At {
        kind: SkillErrorKind,
        location: Location,
        message: String,
    },
    /// The file (or directory) could not be read.
    #[error("{file}: cannot read: {message}")]
    Io { file: String, message: String },
    /// An entity override names an entity the file does not declare.
    #[error(
        "{file}: entity override `{name}`: the file declares no such entity (it declares: {declared})"
    )]
    UnknownOverride {
        file: String,
        name: String,
        declared: String,
    },
}

impl SkillError {
    pub fn kind(&self) -> SkillErrorKind {
        match self {
            SkillError::At { kind, .. } => *kind,
            SkillError::Io { .. } => SkillErrorKind::Io,
            SkillError::UnknownOverride { .. } => SkillErrorKind::UndeclaredEntity,
        }
    }

    pub fn location(&self) -> Option<&Location> {
        match self {
            SkillError::At { location, .. } => Some(location),
            _ => None,
        }
    }
}
