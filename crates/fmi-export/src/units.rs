//! SI units for the `UnitDefinitions` of a model description.
//!
//! Every unit a variable names must be listed here with its exponents of the SI base units, so
//! that importing tools can check connections dimensionally.

/// Exponents of the SI base units (and `rad`) of a unit, FMI 2.0 `BaseUnit` order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BaseUnit {
    /// Kilogram exponent.
    pub kg: i8,
    /// Metre exponent.
    pub m: i8,
    /// Second exponent.
    pub s: i8,
    /// Ampere exponent.
    pub a: i8,
    /// Kelvin exponent.
    pub k: i8,
    /// Mole exponent.
    pub mol: i8,
    /// Candela exponent.
    pub cd: i8,
    /// Radian exponent.
    pub rad: i8,
}

const fn unit(kg: i8, m: i8, s: i8, rad: i8) -> BaseUnit {
    BaseUnit {
        kg,
        m,
        s,
        a: 0,
        k: 0,
        mol: 0,
        cd: 0,
        rad,
    }
}

/// The units metachron models use, by symbol.
pub const UNITS: &[(&str, BaseUnit)] = &[
    ("m", unit(0, 1, 0, 0)),
    ("m2", unit(0, 2, 0, 0)),
    ("m3", unit(0, 3, 0, 0)),
    ("s", unit(0, 0, 1, 0)),
    ("Hz", unit(0, 0, -1, 0)),
    ("1/s", unit(0, 0, -1, 0)),
    ("1/m", unit(0, -1, 0, 0)),
    ("kg", unit(1, 0, 0, 0)),
    ("kg/m3", unit(1, -3, 0, 0)),
    ("m/s", unit(0, 1, -1, 0)),
    ("m/s2", unit(0, 1, -2, 0)),
    ("m2/s", unit(0, 2, -1, 0)),
    ("m3/s", unit(0, 3, -1, 0)),
    ("N", unit(1, 1, -2, 0)),
    ("N/m", unit(1, 0, -2, 0)),
    ("N/m2", unit(1, -1, -2, 0)),
    ("N.s/m", unit(1, 0, -1, 0)),
    ("N.s/m2", unit(1, -1, -1, 0)),
    ("N.m", unit(1, 2, -2, 0)),
    ("N.m2", unit(1, 3, -2, 0)),
    ("Pa", unit(1, -1, -2, 0)),
    ("Pa.s", unit(1, -1, -1, 0)),
    ("J", unit(1, 2, -2, 0)),
    ("W", unit(1, 2, -3, 0)),
    ("rad", unit(0, 0, 0, 1)),
    ("rad/s", unit(0, 0, -1, 1)),
    ("rad/m", unit(0, -1, 0, 1)),
];

/// Looks up the base-unit exponents of a unit symbol.
pub fn base_unit(symbol: &str) -> Option<BaseUnit> {
    UNITS.iter().find(|(s, _)| *s == symbol).map(|(_, u)| *u)
}
