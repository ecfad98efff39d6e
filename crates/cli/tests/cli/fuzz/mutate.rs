//! The fuzzer's structured mutations of shader text: token edits with a dictionary, line
//! edits, nesting chains and preprocessor lines.

use proptest::prelude::Rng;
use proptest::test_runner::TestRng;

/// Replacement tokens: keywords, types, operators, and literals at and past the limits.
const DICTIONARY: &[&str] = &[
    "if",
    "else",
    "for",
    "while",
    "do",
    "switch",
    "case",
    "default:",
    "break;",
    "continue;",
    "return",
    "discard;",
    "struct",
    "uniform",
    "varying",
    "attribute",
    "in",
    "out",
    "inout",
    "const",
    "precision",
    "highp",
    "float",
    "int",
    "uint",
    "bool",
    "double",
    "vec2",
    "vec4",
    "dvec4",
    "mat2",
    "mat4",
    "sampler2D",
    "f32",
    "i32",
    "u32",
    "vec4<f32>",
    "array<f32, 4>",
    "var",
    "let",
    "fn",
    "@builtin(sample_mask)",
    "@location(0)",
    "gl_FragColor",
    "gl_FragCoord",
    "gl_Position",
    "main",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ";",
    ",",
    ".",
    "?",
    ":",
    "=",
    "+",
    "-",
    "*",
    "/",
    "%",
    "!",
    "~",
    "&",
    "|",
    "^",
    "<<",
    ">>",
    "==",
    "<",
    ">",
    "++",
    "--",
    "0",
    "1",
    "-1",
    "2147483648",
    "4294967296",
    "99999999999999999999",
    "0x",
    "1e",
    "1e99999",
    "1.0lf",
    "0.5",
    "1.0h",
    "-0.0",
    "\u{e9}",
    "$",
    "\\",
    "\"",
    "'",
    "\0",
    "#",
];

/// Text from `rng` in `0..n`.
pub(crate) fn below(rng: &mut TestRng, n: usize) -> usize {
    (rng.next_u64() % n.max(1) as u64) as usize
}

/// Splits `text` into tokens (identifiers and numbers, single punctuation, whitespace runs)
/// so that mutations respect token boundaries.
fn tokens(text: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut start = 0;
    let mut chars = text.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        let class = |c: char| {
            if c.is_alphanumeric() || c == '_' || c == '.' {
                0
            } else if c.is_whitespace() {
                1
            } else {
                2
            }
        };
        let k = class(c);
        let end = match chars.peek() {
            Some(&(_, next)) if k != 2 && class(next) == k => continue,
            Some(&(j, _)) => j,
            None => text.len(),
        };
        out.push(&text[start.min(i)..end]);
        start = end;
    }
    out
}

/// One structured mutation of `text`.
pub(super) fn mutate(rng: &mut TestRng, text: &str) -> String {
    let toks = tokens(text);
    let lines: Vec<&str> = text.lines().collect();
    let pick = |rng: &mut TestRng, n: usize| below(rng, n);
    match below(rng, 12) {
        // Tokens.
        0 => {
            let i = pick(rng, toks.len());
            let mut t = toks.clone();
            if i < t.len() {
                t.remove(i);
            }
            t.concat()
        }
        1 => {
            let i = pick(rng, toks.len());
            let mut t = toks.clone();
            if let Some(&tok) = t.get(i) {
                t.insert(i, tok);
            }
            t.concat()
        }
        2 => {
            let i = pick(rng, toks.len().saturating_sub(1));
            let mut t = toks.clone();
            if i + 1 < t.len() {
                t.swap(i, i + 1);
            }
            t.concat()
        }
        3 | 4 => {
            let i = pick(rng, toks.len());
            let word = DICTIONARY[pick(rng, DICTIONARY.len())];
            let mut t = toks.clone();
            if i < t.len() {
                t[i] = word;
            }
            t.concat()
        }
        // Statements (lines).
        5 => {
            let mut l = lines.clone();
            if !l.is_empty() {
                l.remove(pick(rng, l.len()));
            }
            l.join("\n")
        }
        6 => {
            let mut l = lines.clone();
            if !l.is_empty() {
                let line = l[pick(rng, l.len())];
                let at = pick(rng, l.len() + 1);
                l.insert(at, line);
            }
            l.join("\n")
        }
        // Nesting: statement chains, blocks, brackets and prefix operators, up to 600 deep.
        7 | 8 => {
            let depth = 1 + pick(rng, 600);
            let wraps = [
                ("if (true) ", ""),
                ("while (false) ", ""),
                ("{", "}"),
                ("(", ")"),
                ("-", ""),
                ("!", ""),
                ("true ? ", " : 0.0"),
                ("if true { ", "}"),
            ];
            let (open, close) = wraps[pick(rng, wraps.len())];
            let i = pick(rng, toks.len());
            let mut t: Vec<String> = toks.iter().map(|s| (*s).to_owned()).collect();
            if i < t.len() {
                t[i] = format!("{}{}{}", open.repeat(depth), t[i], close.repeat(depth));
            }
            t.concat()
        }
        // The preprocessor.
        _ => {
            let directives = [
                "#define X if (true)",
                "#define main X",
                "#ifdef X",
                "#endif",
                "#version 450",
                "#version 100",
                "#line 99999",
                "#if 1",
                "#else",
                "#undef main",
                "#extension GL_EXT_foo : require",
                "#pragma optimize(off)",
            ];
            let mut l = lines.clone();
            let at = pick(rng, l.len() + 1);
            l.insert(at, directives[pick(rng, directives.len())]);
            l.join("\n")
        }
    }
}
