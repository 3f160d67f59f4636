//! Caps on what a skill file may hold, so hostile input (a file, or XML a coordinator sends
//! to a worker) is refused in bounded time and memory with a located error instead of
//! growing without end.
//!
//! The entity budget follows libxml2's idea (`xmlParserMaxAmplification`, default 5, with an
//! allowance before the factor applies): the bytes produced by entity expansion, plus a fixed
//! cost per reference so that millions of references to an empty entity also count, may not
//! exceed `max_expanded_bytes`, and beyond `expansion_allowance_bytes` may not exceed
//! `max_amplification` times the document's size. The "billion laughs" file (7 levels of 20
//! references, a few hundred bytes that would expand to gigabytes) is stopped after at most a
//! few hundred kilobytes of expansion.
//!
//! The defaults are far above anything a real skill file needs (the thesis's and
//! FCPCodebase's files are a few kilobytes, with tens of slots) and far below what would
//! hurt a worker.

/// The caps applied while reading a skill file. [`Limits::default`] is what
/// [`crate::LoadOptions::default`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Size of one file (or in-memory document), bytes.
    pub max_file_bytes: usize,
    /// Elements in one document.
    pub max_elements: usize,
    /// Nesting depth of elements (the root is depth 1).
    pub max_depth: usize,
    /// Attributes on one element.
    pub max_attributes: usize,
    /// Length of one attribute's raw (unexpanded) value, bytes.
    pub max_attribute_bytes: usize,
    /// `<!ENTITY>` declarations in one DTD.
    pub max_entities: usize,
    /// Nested entity references (an entity whose text refers to another, ...).
    pub max_entity_depth: usize,
    /// Bytes produced by entity expansion in the whole document (see the module doc).
    pub max_expanded_bytes: usize,
    /// Expansion below this many bytes is allowed whatever the amplification.
    pub expansion_allowance_bytes: usize,
    /// Expanded bytes / document bytes, once past the allowance.
    pub max_amplification: usize,
    /// Cost charged per resolved reference, bytes (libxml2 charges 20 too).
    pub reference_cost_bytes: usize,
    /// Slots of one slot behaviour.
    pub max_slots: usize,
    /// Steps of one step behaviour.
    pub max_steps: usize,
    /// Entries of a ParamBehavior (inline or `*.xml` files of its directory).
    pub max_param_entries: usize,
    /// ParamBehaviors nested in ParamBehaviors (inline or through `directory`).
    pub max_param_depth: usize,
    /// Characters of one number or joint id after entity expansion. Above what the writer
    /// writes: Rust's shortest round-trip form of an f64 has no exponent, so 1e308 takes 309
    /// digits and 5e-324 takes 326 characters.
    pub max_number_chars: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_file_bytes: 4 << 20,
            max_elements: 50_000,
            max_depth: 32,
            max_attributes: 32,
            max_attribute_bytes: 16 << 10,
            max_entities: 1_000,
            max_entity_depth: 16,
            max_expanded_bytes: 4 << 20,
            expansion_allowance_bytes: 64 << 10,
            max_amplification: 10,
            reference_cost_bytes: 20,
            max_slots: 4_096,
            max_steps: 4_096,
            max_param_entries: 1_024,
            max_param_depth: 4,
            max_number_chars: 400,
        }
    }
}

/// Human-readable byte counts for limit messages ("4 MiB", "16 KiB", "300 bytes").
pub(crate) fn bytes(n: usize) -> String {
    if n >= 1 << 20 && n.is_multiple_of(1 << 20) {
        format!("{} MiB", n >> 20)
    } else if n >= 1 << 10 && n.is_multiple_of(1 << 10) {
        format!("{} KiB", n >> 10)
    } else {
        format!("{n} bytes")
    }
}
