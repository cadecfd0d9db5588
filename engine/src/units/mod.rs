//! Physical dimensions, units and the small expression language of parameter values.
//!
//! A parameter value in a network file is a YAML number (dimensionless) or a string such as
//! `110 deg`, `3 ms`, `-$theta`, `$phase + 90 deg` or `0.9 * $G_M`. Inside the engine every
//! quantity is SI: angles in radians, times in seconds, frequencies in hertz.

use std::fmt;

/// Exponents of the base dimensions: length, mass, time, current, angle.
///
/// Angle is kept as its own base so that `3 ms` given for an angle is caught, even though SI
/// treats the radian as dimensionless.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub struct Dim(pub [i8; 5]);

impl Dim {
    pub const NONE: Dim = Dim([0, 0, 0, 0, 0]);
    pub const LENGTH: Dim = Dim([1, 0, 0, 0, 0]);
    pub const MASS: Dim = Dim([0, 1, 0, 0, 0]);
    pub const TIME: Dim = Dim([0, 0, 1, 0, 0]);
    pub const ANGLE: Dim = Dim([0, 0, 0, 0, 1]);
    pub const FREQUENCY: Dim = Dim([0, 0, -1, 0, 0]);
    pub const VELOCITY: Dim = Dim([1, 0, -1, 0, 0]);
    pub const ANGULAR_VELOCITY: Dim = Dim([0, 0, -1, 0, 1]);
    pub const FORCE: Dim = Dim([1, 1, -2, 0, 0]);
    pub const TORQUE: Dim = Dim([2, 1, -2, 0, 0]);
    pub const VOLTAGE: Dim = Dim([2, 1, -3, -1, 0]);
    /// Torque per volt (a motor's k_b): N·m/V.
    pub const TORQUE_PER_VOLT: Dim = Dim([0, 0, 1, 1, 0]);
    /// Torque per angular velocity (a motor's k_a): N·m·s/rad.
    pub const TORQUE_PER_ANGULAR_VELOCITY: Dim = Dim([2, 1, -1, 0, -1]);
    pub const TORQUE_PER_ANGLE: Dim = Dim([2, 1, -2, 0, -1]);

    /// The dimension raised to `n`; `None` if an exponent leaves ±[`MAX_EXPONENT`].
    pub fn pow(self, n: i8) -> Option<Dim> {
        let mut d = self.0;
        for e in &mut d {
            *e = e.checked_mul(n).filter(|e| e.abs() <= MAX_EXPONENT)?;
        }
        Some(Dim(d))
    }

    /// The dimension of a product (`sign` 1) or a quotient (`sign` −1); `None` if an exponent
    /// leaves ±[`MAX_EXPONENT`] (no physical quantity comes near it; a hostile one would wrap).
    pub fn combine(self, o: Dim, sign: i8) -> Option<Dim> {
        let mut d = self.0;
        for (a, b) in d.iter_mut().zip(o.0) {
            *a = b
                .checked_mul(sign)
                .and_then(|b| a.checked_add(b))
                .filter(|e| e.abs() <= MAX_EXPONENT)?;
        }
        Some(Dim(d))
    }

    /// A name a user recognises, e.g. "an angle", or the SI form for the rest.
    pub fn describe(self) -> String {
        let named = [
            (Dim::NONE, "a plain number"),
            (Dim::LENGTH, "a length"),
            (Dim::MASS, "a mass"),
            (Dim::TIME, "a time"),
            (Dim::ANGLE, "an angle"),
            (Dim::FREQUENCY, "a frequency"),
            (Dim::VELOCITY, "a velocity"),
            (Dim::ANGULAR_VELOCITY, "an angular velocity"),
            (Dim::FORCE, "a force"),
            (Dim::TORQUE, "a torque"),
            (Dim::VOLTAGE, "a voltage"),
        ];
        match named.iter().find(|(d, _)| *d == self) {
            Some((_, n)) => (*n).to_string(),
            None => format!("a quantity in {}", self.si_unit()),
        }
    }

    /// The SI unit symbol for this dimension, e.g. `rad/s`, `kg·m^2·s^-2`.
    pub fn si_unit(self) -> String {
        let named = [
            (Dim::NONE, ""),
            (Dim::ANGLE, "rad"),
            (Dim::TIME, "s"),
            (Dim::FREQUENCY, "Hz"),
            (Dim::LENGTH, "m"),
            (Dim::MASS, "kg"),
            (Dim::VELOCITY, "m/s"),
            (Dim::ANGULAR_VELOCITY, "rad/s"),
            (Dim::FORCE, "N"),
            (Dim::TORQUE, "N·m"),
            (Dim::VOLTAGE, "V"),
        ];
        if let Some((_, n)) = named.iter().find(|(d, _)| *d == self) {
            return (*n).to_string();
        }
        let names = ["m", "kg", "s", "A", "rad"];
        let parts: Vec<String> = self
            .0
            .iter()
            .zip(names)
            .filter(|(e, _)| **e != 0)
            .map(|(e, n)| {
                if *e == 1 {
                    n.to_string()
                } else {
                    format!("{n}^{e}")
                }
            })
            .collect();
        parts.join("·")
    }

    /// The help for a value of the wrong dimension: how to write one of this dimension.
    pub fn how_to_write(self) -> String {
        if self == Dim::NONE {
            "write it without a unit, e.g. `2.5`".into()
        } else {
            format!("write it in {}", self.example_units())
        }
    }

    /// Units a user may write for this dimension, for suggestions.
    pub fn example_units(self) -> &'static str {
        match self {
            d if d == Dim::ANGLE => "deg or rad, e.g. `110 deg`",
            d if d == Dim::TIME => "s or ms, e.g. `3 ms`",
            d if d == Dim::FREQUENCY => "Hz or kHz, e.g. `1 kHz`",
            d if d == Dim::LENGTH => "m, cm or mm, e.g. `23 cm`",
            d if d == Dim::MASS => "kg or g, e.g. `76 kg`",
            d if d == Dim::FORCE => "N, e.g. `9.81 N`",
            d if d == Dim::TORQUE => "N·m, e.g. `0.5 N·m`",
            d if d == Dim::VOLTAGE => "V, e.g. `4.8 V`",
            d if d == Dim::VELOCITY => "m/s or cm/s, e.g. `41 cm/s`",
            d if d == Dim::ANGULAR_VELOCITY => "deg/s or rad/s, e.g. `90 deg/s`",
            d if d == Dim::TORQUE_PER_ANGLE => "N·m/rad, e.g. `5.6 N·m/rad`",
            d if d == Dim::TORQUE_PER_ANGULAR_VELOCITY => "N·m·s/rad, e.g. `0.1 N·m·s/rad`",
            _ => "SI units",
        }
    }
}

/// Largest exponent of a base dimension in any unit or value.
pub const MAX_EXPONENT: i8 = 32;

impl fmt::Display for Dim {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe())
    }
}

/// A value in SI with its dimension.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Quantity {
    pub value: f64,
    pub dim: Dim,
}

impl Quantity {
    pub fn plain(value: f64) -> Self {
        Quantity {
            value,
            dim: Dim::NONE,
        }
    }
}

/// Every unit a network file may name: symbol, factor to SI, dimension.
const UNITS: &[(&str, f64, Dim)] = &[
    ("rad", 1.0, Dim::ANGLE),
    ("deg", std::f64::consts::PI / 180.0, Dim::ANGLE),
    ("°", std::f64::consts::PI / 180.0, Dim::ANGLE),
    ("s", 1.0, Dim::TIME),
    ("ms", 1e-3, Dim::TIME),
    ("us", 1e-6, Dim::TIME),
    ("µs", 1e-6, Dim::TIME),
    ("min", 60.0, Dim::TIME),
    ("Hz", 1.0, Dim::FREQUENCY),
    ("kHz", 1e3, Dim::FREQUENCY),
    ("m", 1.0, Dim::LENGTH),
    ("cm", 1e-2, Dim::LENGTH),
    ("mm", 1e-3, Dim::LENGTH),
    ("kg", 1.0, Dim::MASS),
    ("g", 1e-3, Dim::MASS),
    ("N", 1.0, Dim::FORCE),
    ("Nm", 1.0, Dim::TORQUE),
    ("V", 1.0, Dim::VOLTAGE),
    ("mV", 1e-3, Dim::VOLTAGE),
    ("A", 1.0, Dim([0, 0, 0, 1, 0])),
];

/// Names of all units, for suggestions.
pub fn unit_names() -> impl Iterator<Item = &'static str> {
    UNITS.iter().map(|u| u.0)
}

fn unit(sym: &str) -> Option<(f64, Dim)> {
    UNITS.iter().find(|u| u.0 == sym).map(|u| (u.1, u.2))
}

mod expr;
pub use expr::{parse_expr, parse_unit, Expr, ExprError, MAX_TERMS};

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(s: &str) -> Quantity {
        parse_expr(s)
            .unwrap()
            .eval(&mut |n| match n {
                "theta" => Some(Ok(Quantity {
                    value: 1.0,
                    dim: Dim::ANGLE,
                })),
                _ => None,
            })
            .unwrap()
    }

    #[test]
    fn units_convert_to_si() {
        assert!((eval("110 deg").value - 110f64.to_radians()).abs() < 1e-15);
        assert_eq!(
            eval("3 ms"),
            Quantity {
                value: 3e-3,
                dim: Dim::TIME
            }
        );
        assert_eq!(eval("23 cm").dim, Dim::LENGTH);
        assert!((eval("23 cm").value - 0.23).abs() < 1e-15);
        assert_eq!(eval("2 N·m").dim, Dim::TORQUE);
        assert_eq!(eval("2 N*m").dim, Dim::TORQUE);
        assert_eq!(eval("2 Nm").dim, Dim::TORQUE);
        assert_eq!(eval("4.8 V").dim, Dim::VOLTAGE);
        assert_eq!(
            eval("1 kHz"),
            Quantity {
                value: 1000.0,
                dim: Dim::FREQUENCY
            }
        );
        assert_eq!(eval("76 kg").dim, Dim::MASS);
        assert_eq!(eval("9.81 N").dim, Dim::FORCE);
        assert_eq!(eval("90 deg/s").dim, Dim::ANGULAR_VELOCITY);
        assert_eq!(eval("1 m/s^2").dim, Dim([1, 0, -2, 0, 0]));
        assert_eq!(eval("1e-3 s").value, 1e-3);
    }

    #[test]
    fn expressions_mirror_and_shift() {
        assert_eq!(
            eval("-$theta"),
            Quantity {
                value: -1.0,
                dim: Dim::ANGLE
            }
        );
        let q = eval("$theta + 90 deg");
        assert!((q.value - (1.0 + std::f64::consts::FRAC_PI_2)).abs() < 1e-15);
        assert_eq!(eval("0.9 * $theta").value, 0.9);
        assert_eq!(eval("2 m * $theta").dim, Dim([1, 0, 0, 0, 1]));
        assert_eq!(eval("(1 + 2) * 3").value, 9.0);
    }

    #[test]
    fn errors_point_at_the_culprit() {
        let e = parse_expr("3 dgr").unwrap_err();
        assert_eq!(e.offset, 2);
        assert_eq!(e.help.as_deref(), Some("did you mean `deg`?"));
        let e = parse_expr("1 deg + 2 ms")
            .unwrap()
            .eval(&mut |_| None)
            .unwrap_err();
        assert_eq!(e.message, "cannot add an angle and a time");
        assert!(parse_expr(&"(".repeat(10_000)).is_err());
    }
}
