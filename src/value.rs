//! The one reading of a scalar value a user writes for a shader's input: `halfway specialize
//! --constant`, a scene's `[constants]` table and a `--uniforms` file all say what a uniform
//! or an override holds, and all three must take and refuse the same values. A value keeps the
//! form it was written in ([`Scalar`]) until it meets the type it sets ([`Kind`]), because
//! only then is `true` for a float, `1.5` for an int or `2147483648` for an `int` wrong;
//! folding it into an `f64` first is what turned the last one into `i32::MAX` silently.
//!
//! The core holds no TOML parser (a build script's dependency stays naga-only): each file
//! format's reader makes [`Scalar`]s of its own values and hands them here.

use std::fmt;

/// A scalar as it was written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scalar {
    /// `true` or `false`.
    Bool(bool),
    /// A whole number written without a fraction or exponent.
    Int(i64),
    /// Any other number.
    Float(f64),
}

/// What a shader's scalar holds, which decides the values it takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A floating-point number (any width).
    Float,
    /// A 32-bit signed integer.
    Int,
    /// A 32-bit unsigned integer.
    Uint,
    /// A boolean.
    Bool,
}

impl Kind {
    /// The kind of a naga scalar type.
    pub fn of(scalar: naga::Scalar) -> Kind {
        match scalar.kind {
            naga::ScalarKind::Sint => Kind::Int,
            naga::ScalarKind::Uint => Kind::Uint,
            naga::ScalarKind::Bool => Kind::Bool,
            _ => Kind::Float,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Kind::Float => "a float",
            Kind::Int => "an int",
            Kind::Uint => "a uint",
            Kind::Bool => "a bool",
        }
    }
}

impl Scalar {
    /// Reads a value as the command line writes it: `true`, `false`, `-3`, `1.5`, `1e3`.
    pub fn parse(text: &str) -> Result<Scalar, String> {
        let text = text.trim();
        match text {
            "true" => return Ok(Scalar::Bool(true)),
            "false" => return Ok(Scalar::Bool(false)),
            _ => {}
        }
        if let Ok(i) = text.parse::<i64>() {
            return Ok(Scalar::Int(i));
        }
        text.parse::<f64>()
            .map(Scalar::Float)
            .map_err(|_| format!("`{text}` is not a number or a boolean"))
    }

    /// The number the value stands for, without a type to check it against (booleans as 0
    /// and 1): what a reader stores before it knows the type.
    pub fn number(self) -> f64 {
        match self {
            Scalar::Bool(b) => f64::from(u8::from(b)),
            Scalar::Int(i) => i as f64,
            Scalar::Float(f) => f,
        }
    }

    /// The value as `kind` holds it (booleans as 0 and 1), or why `kind` does not take it:
    /// a boolean for a number, a fraction for an integer, an integer out of its 32-bit range,
    /// a number that is not finite.
    pub fn read_as(self, kind: Kind) -> Result<f64, String> {
        let refuse = |why: &str| Err(format!("{} takes {why}, not {self}", kind.name()));
        let whole = |x: f64| match self {
            Scalar::Int(_) => true,
            _ => x.fract() == 0.0,
        };
        match (kind, self) {
            // 0 and 1 stand for false and true, as GLSL's `bool(int)` reads them.
            (Kind::Bool, _) if matches!(self.number(), 0.0 | 1.0) => Ok(self.number()),
            (Kind::Bool, _) => refuse("true or false"),
            (_, Scalar::Bool(_)) => refuse("a number"),
            (_, Scalar::Float(f)) if !f.is_finite() => refuse("a finite number"),
            (Kind::Float, _) => Ok(self.number()),
            (Kind::Int, _) => {
                let x = self.number();
                if !whole(x) {
                    refuse("a whole number")
                } else if !(f64::from(i32::MIN)..=f64::from(i32::MAX)).contains(&x) {
                    refuse("a whole number from -2147483648 to 2147483647")
                } else {
                    Ok(x)
                }
            }
            (Kind::Uint, _) => {
                let x = self.number();
                if !whole(x) {
                    refuse("a whole number")
                } else if !(0.0..=f64::from(u32::MAX)).contains(&x) {
                    refuse("a whole number from 0 to 4294967295")
                } else {
                    Ok(x)
                }
            }
        }
    }
}

impl fmt::Display for Scalar {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Scalar::Bool(b) => write!(f, "{b}"),
            Scalar::Int(i) => write!(f, "{i}"),
            Scalar::Float(x) => write!(f, "{x}"),
        }
    }
}
