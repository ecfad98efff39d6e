//! The variant space the tuner searches, as plain values: which choices, and which of their
//! combinations.

use halfway::variant::{Choice, Variant, CHOICES};

/// Choices the tuner leaves out, with the reason the report gives. `gouraud` lights per
/// vertex, and the stress check probes the fragment stage; `mediump` and `f16` change the
/// precision of the arithmetic, whose NaN/Inf on the stress domain the probe (source forms
/// only) cannot see, so the tuner cannot vouch for them.
pub const NOT_SEARCHED: &[(&str, &str)] = &[
    (
        "gouraud",
        "lights per vertex; the stress check probes the fragment stage",
    ),
    (
        "mediump",
        "a precision pass; the stress probe runs source forms only",
    ),
    (
        "f16",
        "a precision pass; the stress probe runs source forms only",
    ),
];

/// The choices the tuner tries, in axis order.
pub fn searched() -> Vec<&'static Choice> {
    CHOICES
        .iter()
        .filter(|c| NOT_SEARCHED.iter().all(|(name, _)| *name != c.name))
        .collect()
}

/// Every combination of `survivors` (single choices that stayed within the budget), at most
/// one per axis and at least two choices, that [`Variant::check`] accepts, in a fixed order;
/// at most `limit` of them (the report says when the limit cut the list).
pub fn combinations(survivors: &[&'static Choice], limit: usize) -> (Vec<Variant>, bool) {
    let mut axes: Vec<Vec<&'static Choice>> = Vec::new();
    for choice in survivors {
        match axes.iter_mut().find(|a| a[0].axis == choice.axis) {
            Some(axis) => axis.push(choice),
            None => axes.push(vec![choice]),
        }
    }
    // Mixed-radix count over the axes: digit 0 is "none of this axis".
    let total: usize = axes.iter().map(|a| a.len() + 1).product();
    let mut out = Vec::new();
    let mut cut = false;
    for mut index in 0..total {
        let mut names = Vec::new();
        for axis in &axes {
            let digit = index % (axis.len() + 1);
            index /= axis.len() + 1;
            if digit > 0 {
                names.push(axis[digit - 1].name);
            }
        }
        if names.len() < 2 {
            continue;
        }
        let Ok(variant) = Variant::parse(&names.join("+")) else {
            continue;
        };
        if out.len() == limit {
            cut = true;
            break;
        }
        out.push(variant);
    }
    (out, cut)
}
