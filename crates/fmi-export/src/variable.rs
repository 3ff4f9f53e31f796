//! The variable table: the one source of truth for a model's FMI variables.
//!
//! A model lists its variables once; the value reference of a variable is its position in the
//! table. The model description, the checks of every `fmi2Set*` call and the value access all
//! derive from that list.

use std::fmt;

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the environment before initialization (or while running, when tunable).
    Parameter,
    /// Computed by the model from parameters.
    CalculatedParameter,
    /// Set by the environment while the model runs.
    Input,
    /// Computed by the model, read by the environment.
    Output,
    /// Internal, readable for diagnostics.
    Local,
}

impl Causality {
    fn as_str(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// May change at communication points through `fmi2Set*`.
    Tunable,
    /// Changes only at communication points.
    Discrete,
    /// May change at any time.
    Continuous,
}

impl Variability {
    fn as_str(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// Initialized with the start value.
    Exact,
    /// The start value is a guess, the model may change it during initialization.
    Approx,
    /// Computed by the model during initialization.
    Calculated,
}

impl Initial {
    fn as_str(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Approx => "approx",
            Self::Calculated => "calculated",
        }
    }
}

/// The type of a variable with its type-specific attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableType {
    /// `fmi2Real`, with an SI unit (see [`crate::units`]) and an optional range.
    Real {
        /// Unit symbol, e.g. `"N/m"`; `None` for dimensionless.
        unit: Option<&'static str>,
        /// Smallest allowed value.
        min: Option<f64>,
        /// Largest allowed value.
        max: Option<f64>,
        /// Whether NaN and infinities may be set (rejected with `fmi2Error` otherwise).
        allow_non_finite: bool,
    },
    /// `fmi2Integer` with an optional range.
    Integer {
        /// Smallest allowed value.
        min: Option<i32>,
        /// Largest allowed value.
        max: Option<i32>,
    },
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
}

impl VariableType {
    /// The element name in the model description (`Real`, `Integer`, ...).
    pub fn name(&self) -> &'static str {
        match self {
            Self::Real { .. } => "Real",
            Self::Integer { .. } => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
        }
    }
}

/// A start value.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    /// Real start value.
    Real(f64),
    /// Integer start value.
    Integer(i32),
    /// Boolean start value.
    Boolean(bool),
    /// String start value.
    String(String),
}

impl fmt::Display for Start {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            // `{:?}` of f64 is the shortest string that round-trips exactly.
            Self::Real(v) => write!(f, "{v:?}"),
            Self::Integer(v) => write!(f, "{v}"),
            Self::Boolean(v) => write!(f, "{v}"),
            Self::String(v) => write!(f, "{v}"),
        }
    }
}

/// One scalar variable of the table. Build it with the constructors (`real_parameter`,
/// `real_input`, `real_output`, ...) and refine it with the builder methods.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name under the structured naming convention, e.g. `cilium[2].r[5,1]`.
    pub name: String,
    /// What the variable is, with its unit.
    pub description: String,
    /// Type and type attributes.
    pub kind: VariableType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute (`None` for inputs).
    pub initial: Option<Initial>,
    /// Start value, required for inputs and for `initial` exact or approx.
    pub start: Option<Start>,
    /// For outputs: names of the inputs this output depends on directly (within a step).
    pub depends_on: Vec<String>,
}

fn real(unit: Option<&'static str>) -> VariableType {
    VariableType::Real {
        unit,
        min: None,
        max: None,
        allow_non_finite: false,
    }
}

impl Variable {
    fn new(
        name: impl Into<String>,
        description: impl Into<String>,
        kind: VariableType,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        start: Option<Start>,
    ) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            kind,
            causality,
            variability,
            initial,
            start,
            depends_on: Vec::new(),
        }
    }

    /// A fixed real parameter with an exact start value.
    pub fn real_parameter(
        name: impl Into<String>,
        description: impl Into<String>,
        unit: Option<&'static str>,
        start: f64,
    ) -> Self {
        Self::new(
            name,
            description,
            real(unit),
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Some(Start::Real(start)),
        )
    }

    /// A fixed integer parameter.
    pub fn integer_parameter(
        name: impl Into<String>,
        description: impl Into<String>,
        start: i32,
    ) -> Self {
        Self::new(
            name,
            description,
            VariableType::Integer {
                min: None,
                max: None,
            },
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Some(Start::Integer(start)),
        )
    }

    /// A fixed boolean parameter.
    pub fn boolean_parameter(
        name: impl Into<String>,
        description: impl Into<String>,
        start: bool,
    ) -> Self {
        Self::new(
            name,
            description,
            VariableType::Boolean,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Some(Start::Boolean(start)),
        )
    }

    /// A fixed string parameter.
    pub fn string_parameter(
        name: impl Into<String>,
        description: impl Into<String>,
        start: impl Into<String>,
    ) -> Self {
        Self::new(
            name,
            description,
            VariableType::String,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Some(Start::String(start.into())),
        )
    }

    /// A continuous real input with its start value.
    pub fn real_input(
        name: impl Into<String>,
        description: impl Into<String>,
        unit: Option<&'static str>,
        start: f64,
    ) -> Self {
        Self::new(
            name,
            description,
            real(unit),
            Causality::Input,
            Variability::Continuous,
            None,
            Some(Start::Real(start)),
        )
    }

    /// A continuous real output computed by the model (`initial = calculated`).
    pub fn real_output(
        name: impl Into<String>,
        description: impl Into<String>,
        unit: Option<&'static str>,
    ) -> Self {
        Self::new(
            name,
            description,
            real(unit),
            Causality::Output,
            Variability::Continuous,
            Some(Initial::Calculated),
            None,
        )
    }

    /// A real parameter computed by the model from the others.
    pub fn real_calculated_parameter(
        name: impl Into<String>,
        description: impl Into<String>,
        unit: Option<&'static str>,
    ) -> Self {
        Self::new(
            name,
            description,
            real(unit),
            Causality::CalculatedParameter,
            Variability::Fixed,
            Some(Initial::Calculated),
            None,
        )
    }

    /// A continuous real local variable (a diagnostic), computed by the model.
    pub fn real_local(
        name: impl Into<String>,
        description: impl Into<String>,
        unit: Option<&'static str>,
    ) -> Self {
        Self::new(
            name,
            description,
            real(unit),
            Causality::Local,
            Variability::Continuous,
            Some(Initial::Calculated),
            None,
        )
    }

    /// Make a parameter tunable (settable between steps).
    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// Make an input or output discrete (changes only at communication points).
    pub fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }

    /// Smallest allowed value (reals and integers; setting a smaller value is an error).
    pub fn min(mut self, value: f64) -> Self {
        match &mut self.kind {
            VariableType::Real { min, .. } => *min = Some(value),
            VariableType::Integer { min, .. } => *min = Some(value as i32),
            _ => {}
        }
        self
    }

    /// Largest allowed value (reals and integers).
    pub fn max(mut self, value: f64) -> Self {
        match &mut self.kind {
            VariableType::Real { max, .. } => *max = Some(value),
            VariableType::Integer { max, .. } => *max = Some(value as i32),
            _ => {}
        }
        self
    }

    /// Allow NaN and infinities to be set (they are rejected by default).
    pub fn allow_non_finite(mut self) -> Self {
        if let VariableType::Real {
            allow_non_finite, ..
        } = &mut self.kind
        {
            *allow_non_finite = true;
        }
        self
    }

    /// Declare the inputs an output depends on directly (direct feedthrough).
    pub fn depends_on<S: Into<String>>(mut self, inputs: impl IntoIterator<Item = S>) -> Self {
        self.depends_on = inputs.into_iter().map(Into::into).collect();
        self
    }

    /// Checks the causality / variability / initial / start combination against the FMI 2.0
    /// table (section 2.2.7 of the standard).
    pub fn check(&self) -> Result<(), String> {
        use Causality as C;
        use Initial as I;
        use Variability as V;
        let legal_initials: &[Option<I>] = match (self.causality, self.variability) {
            (C::Parameter, V::Fixed | V::Tunable) => &[Some(I::Exact)],
            (C::CalculatedParameter, V::Fixed | V::Tunable) => {
                &[Some(I::Calculated), Some(I::Approx)]
            }
            (C::Input, V::Discrete | V::Continuous) => &[None],
            (C::Output, V::Constant) => &[Some(I::Exact)],
            (C::Output | C::Local, V::Discrete | V::Continuous) => {
                &[Some(I::Calculated), Some(I::Exact), Some(I::Approx)]
            }
            (C::Local, V::Constant) => &[Some(I::Exact)],
            (C::Local, V::Fixed | V::Tunable) => &[Some(I::Calculated), Some(I::Approx)],
            (c, v) => {
                return Err(format!(
                    "variable '{}': causality '{}' with variability '{}' is not allowed by FMI 2.0",
                    self.name,
                    c.as_str(),
                    v.as_str()
                ));
            }
        };
        if !legal_initials.contains(&self.initial) {
            return Err(format!(
                "variable '{}': initial '{}' is not allowed for causality '{}' and variability '{}'",
                self.name,
                self.initial.map_or("(none)", Initial::as_str),
                self.causality.as_str(),
                self.variability.as_str()
            ));
        }
        let needs_start =
            self.causality == C::Input || matches!(self.initial, Some(I::Exact | I::Approx));
        match (&self.start, needs_start) {
            (None, true) => Err(format!("variable '{}' needs a start value", self.name)),
            (Some(_), false) => Err(format!(
                "variable '{}' must not have a start value (initial = calculated)",
                self.name
            )),
            _ => Ok(()),
        }?;
        if !self.depends_on.is_empty() && self.causality != C::Output {
            return Err(format!(
                "variable '{}': only outputs declare dependencies",
                self.name
            ));
        }
        Ok(())
    }

    /// Whether `fmi2Set*` may set this variable in the given phase (FMI 2.0 section 4.2.4).
    pub fn settable_in(&self, phase: SetPhase) -> bool {
        if self.variability == Variability::Constant {
            return false;
        }
        match phase {
            SetPhase::Instantiated => {
                matches!(self.initial, Some(Initial::Exact | Initial::Approx))
                    || self.causality == Causality::Input
            }
            SetPhase::Initialization => {
                self.initial == Some(Initial::Exact) || self.causality == Causality::Input
            }
            SetPhase::Stepping => {
                self.causality == Causality::Input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable)
            }
        }
    }

    /// The attributes of the type element (`unit="m" min="0"`), for the model description.
    pub(crate) fn type_attributes(&self) -> Vec<(&'static str, String)> {
        let mut attributes = Vec::new();
        match &self.kind {
            VariableType::Real { unit, min, max, .. } => {
                if let Some(unit) = unit {
                    attributes.push(("unit", (*unit).to_owned()));
                }
                if let Some(min) = min {
                    attributes.push(("min", format!("{min:?}")));
                }
                if let Some(max) = max {
                    attributes.push(("max", format!("{max:?}")));
                }
            }
            VariableType::Integer { min, max } => {
                if let Some(min) = min {
                    attributes.push(("min", min.to_string()));
                }
                if let Some(max) = max {
                    attributes.push(("max", max.to_string()));
                }
            }
            VariableType::Boolean | VariableType::String => {}
        }
        if let Some(start) = &self.start {
            attributes.push(("start", start.to_string()));
        }
        attributes
    }

    pub(crate) fn causality_str(&self) -> &'static str {
        self.causality.as_str()
    }

    pub(crate) fn variability_str(&self) -> &'static str {
        self.variability.as_str()
    }

    pub(crate) fn initial_str(&self) -> Option<&'static str> {
        self.initial.map(Initial::as_str)
    }
}

/// The phases in which `fmi2Set*` is allowed, each with its own set of settable variables.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetPhase {
    /// After `fmi2Instantiate`, before `fmi2EnterInitializationMode`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    Initialization,
    /// At communication points.
    Stepping,
}
