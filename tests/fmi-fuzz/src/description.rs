//! What the fuzzer reads from a `modelDescription.xml`, as a host does: the GUID and the
//! variables with their type, causality, variability, initial, range and start value.

/// The type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `Real`.
    Real,
    /// `Integer` (and `Enumeration`).
    Integer,
    /// `Boolean`.
    Boolean,
    /// `String`.
    String,
}

impl Kind {
    /// All kinds, in the order of the get/set functions.
    pub const ALL: [Kind; 4] = [Kind::Real, Kind::Integer, Kind::Boolean, Kind::String];
}

/// One `ScalarVariable`.
#[derive(Debug, Clone)]
pub struct Var {
    /// `name`.
    pub name: String,
    /// `valueReference`.
    pub vr: u32,
    /// The type element.
    pub kind: Kind,
    /// `causality` (default `local`).
    pub causality: String,
    /// `variability` (default `continuous`).
    pub variability: String,
    /// `initial`, with the standard's default for the causality and variability.
    pub initial: Option<String>,
    /// `min` of a Real or Integer.
    pub min: Option<f64>,
    /// `max` of a Real or Integer.
    pub max: Option<f64>,
    /// `start`, as written.
    pub start: Option<String>,
}

/// The phases of `fmi2Set*` (FMI 2.0 section 3.2.3 and the table of section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// After instantiation.
    Instantiated,
    /// Initialization mode.
    Initialization,
    /// At a communication point.
    Stepping,
}

impl Var {
    /// Whether `fmi2Set*` may set the variable in a phase: not a constant; before
    /// initialization a variable with `initial` exact or approx, or an input; during
    /// initialization `initial = exact` or an input; while stepping an input or a tunable
    /// parameter.
    pub fn settable(&self, phase: Phase) -> bool {
        if self.variability == "constant" {
            return false;
        }
        let input = self.causality == "input";
        let initial = self.initial.as_deref();
        match phase {
            Phase::Instantiated => input || matches!(initial, Some("exact" | "approx")),
            Phase::Initialization => input || initial == Some("exact"),
            Phase::Stepping => {
                input || (self.causality == "parameter" && self.variability == "tunable")
            }
        }
    }
}

/// The parts of a model description the fuzzer needs.
#[derive(Debug, Clone)]
pub struct Description {
    /// `guid`.
    pub guid: String,
    /// `modelIdentifier` of `CoSimulation`.
    pub model_identifier: String,
    /// The variables, indexed by value reference.
    pub vars: Vec<Var>,
    /// `DefaultExperiment` `stepSize`.
    pub step_size: f64,
}

impl Description {
    /// Parses a model description.
    pub fn parse(xml: &str) -> Result<Self, String> {
        let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
        let root = doc.root_element();
        let guid = root.attribute("guid").ok_or("no guid")?.to_owned();
        let model_identifier = root
            .children()
            .find(|n| n.has_tag_name("CoSimulation"))
            .and_then(|n| n.attribute("modelIdentifier"))
            .ok_or("no CoSimulation modelIdentifier")?
            .to_owned();
        let step_size = root
            .children()
            .find(|n| n.has_tag_name("DefaultExperiment"))
            .and_then(|n| n.attribute("stepSize"))
            .and_then(|s| s.parse().ok())
            .unwrap_or(1e-3);
        let mut vars = Vec::new();
        let variables = root
            .children()
            .find(|n| n.has_tag_name("ModelVariables"))
            .ok_or("no ModelVariables")?;
        for v in variables
            .children()
            .filter(|n| n.has_tag_name("ScalarVariable"))
        {
            let name = v
                .attribute("name")
                .ok_or("variable without name")?
                .to_owned();
            let vr: u32 = v
                .attribute("valueReference")
                .and_then(|s| s.parse().ok())
                .ok_or_else(|| format!("{name}: no valueReference"))?;
            let element = v
                .children()
                .find(|n| n.is_element())
                .ok_or_else(|| format!("{name}: no type element"))?;
            let kind = match element.tag_name().name() {
                "Real" => Kind::Real,
                "Integer" | "Enumeration" => Kind::Integer,
                "Boolean" => Kind::Boolean,
                "String" => Kind::String,
                other => return Err(format!("{name}: unknown type {other}")),
            };
            let causality = v.attribute("causality").unwrap_or("local").to_owned();
            let variability = v
                .attribute("variability")
                .unwrap_or("continuous")
                .to_owned();
            let initial =
                v.attribute("initial")
                    .map(str::to_owned)
                    .or_else(|| match causality.as_str() {
                        "parameter" => Some("exact".to_owned()),
                        "output" | "local" | "calculatedParameter" => Some("calculated".to_owned()),
                        _ => None,
                    });
            let number = |key: &str| element.attribute(key).and_then(|s| s.parse().ok());
            vars.push(Var {
                name,
                vr,
                kind,
                causality,
                variability,
                initial,
                min: number("min"),
                max: number("max"),
                start: element.attribute("start").map(str::to_owned),
            });
        }
        if vars.iter().enumerate().any(|(i, v)| v.vr as usize != i) {
            return Err("value references are not 0, 1, 2, ... in order".to_owned());
        }
        Ok(Self {
            guid,
            model_identifier,
            vars,
            step_size,
        })
    }
}
