//! The vectors ES 1.00 guarantees for uniforms, varyings and attributes (the minimum
//! `gl_Max*` values of Appendix A.7), and how many a stage's values take in its packing grid
//! of 4-column rows. Beyond them a WebGL1 device may refuse the program, so the writer does.

use naga::{Handle, Module, TypeInner};

use super::refusals::{Refusal, Why};

/// The vectors ES 1.00 guarantees (the minimum `gl_Max*` values).
pub(super) const VERTEX_UNIFORM_VECTORS: u32 = 128;
pub(super) const FRAGMENT_UNIFORM_VECTORS: u32 = 16;
pub(super) const VARYING_VECTORS: u32 = 8;
pub(super) const VERTEX_ATTRIBUTES: u32 = 8;

/// (rows, columns) a value takes in Appendix A.7's grid of 4-column vectors.
pub(super) fn rows(module: &Module, inner: &TypeInner) -> (u32, u32) {
    match *inner {
        TypeInner::Scalar(_) => (1, 1),
        TypeInner::Vector { size, .. } => (1, size as u32),
        TypeInner::Matrix { columns, rows, .. } => (columns as u32, rows as u32),
        TypeInner::Array { base, size, .. } => {
            let n = match size {
                naga::ArraySize::Constant(n) => n.get(),
                _ => 1,
            };
            let (r, c) = rows(module, &module.types[base].inner);
            (r * n, c)
        }
        TypeInner::Struct { ref members, .. } => {
            // Each member is packed on its own: a struct's rows are its members'.
            let r = members
                .iter()
                .map(|m| rows(module, &module.types[m.ty].inner).0)
                .sum();
            (r, 4)
        }
        _ => (1, 4),
    }
}

/// Appendix A.7's packing, in its order: variables of 4 columns take whole rows, then those
/// of 3 columns (each leaving one column), then those of 2 (two to a row), then single
/// columns fill what is left. The rows this needs.
fn packed_rows(items: &[(u32, u32, naga::Span)]) -> u32 {
    let by = |c: u32| items.iter().filter(|i| i.1 == c).map(|i| i.0).sum::<u32>();
    let (four, three, two, one) = (by(4), by(3), by(2), by(1));
    let two_rows = two.div_ceil(2);
    let mut free_singles = three + if two % 2 == 1 { 2 } else { 0 };
    let mut rows = four + three + two_rows;
    let mut singles = one;
    let used = singles.min(free_singles);
    singles -= used;
    free_singles -= used;
    let _ = free_singles;
    rows += singles.div_ceil(4);
    rows
}

pub(super) fn check_count(
    items: &[(u32, u32, naga::Span)],
    limit: u32,
    what: &str,
    vectors: &str,
    global: Option<Handle<naga::GlobalVariable>>,
) -> Result<(), Refusal> {
    let needed = match what {
        "attribute" => items.iter().map(|i| i.0).sum(),
        _ => packed_rows(items),
    };
    if needed <= limit {
        return Ok(());
    }
    let why = Why::new(
        format!("the {what}s take {needed} vectors, and ES 1.00 guarantees {limit} {vectors}"),
        "a WebGL1 device may offer more, but only this many are certain: fewer or smaller values, or GLSL ES 3.00",
    );
    // At the values declared last first (for a uniform, its first use): the ones that do
    // not fit.
    let spans = items.iter().rev().map(|i| i.2).collect();
    Err(Refusal::at_any(spans, global, why))
}
