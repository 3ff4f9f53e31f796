//! `modelDescription.xml`, generated from a model's [`ModelInfo`] and variable table.
//!
//! The GUID is a name-based UUID (v5) of the description without it, so it changes whenever
//! anything in the description changes and is reproducible otherwise.

use std::collections::{BTreeSet, HashMap};
use std::fmt::Write;

use crate::log::LogCategory;
use crate::model::{FmuModel, ModelInfo};
use crate::units;
use crate::variable::{Causality, Initial, Variable};

/// A generated model description.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelDescription {
    /// The GUID, `{xxxxxxxx-...}`.
    pub guid: String,
    /// The complete `modelDescription.xml`.
    pub xml: String,
}

/// Generates the model description of a model for a configuration.
pub fn model_description<M: FmuModel>(config: &M::Config) -> Result<ModelDescription, String> {
    generate(&M::info(config), &M::variables(config))
}

/// Checks a variable table: legal attribute combinations, unique names, known units,
/// dependencies that name inputs.
pub fn check_variables(variables: &[Variable]) -> Result<(), String> {
    let mut names = HashMap::new();
    for (vr, v) in variables.iter().enumerate() {
        v.check()?;
        if let Some(previous) = names.insert(v.name.as_str(), vr) {
            return Err(format!(
                "variable name '{}' is used twice (value references {previous} and {vr})",
                v.name
            ));
        }
        if let crate::variable::VariableType::Real {
            unit: Some(unit), ..
        } = v.kind
            && units::base_unit(unit).is_none()
        {
            return Err(format!(
                "variable '{}': unit '{unit}' is not in metachron_fmi::units::UNITS",
                v.name
            ));
        }
    }
    for v in variables {
        for input in &v.depends_on {
            match names.get(input.as_str()) {
                Some(&i) if variables[i].causality == Causality::Input => {}
                _ => {
                    return Err(format!(
                        "output '{}' depends on '{input}', which is not an input",
                        v.name
                    ));
                }
            }
        }
    }
    Ok(())
}

fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

fn generate(info: &ModelInfo, variables: &[Variable]) -> Result<ModelDescription, String> {
    check_variables(variables)?;
    let placeholder = "GUID_PLACEHOLDER";
    let body = render(info, variables, placeholder);
    let uuid = uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_URL, body.as_bytes());
    let guid = format!("{{{uuid}}}");
    Ok(ModelDescription {
        xml: body.replace(placeholder, &guid),
        guid,
    })
}

fn render(info: &ModelInfo, variables: &[Variable], guid: &str) -> String {
    let mut x = String::new();
    let w = &mut x;
    // `write!` into a String cannot fail.
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{guid}" description="{}" version="{}" generationTool="metachron-fmi {}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        escape(&info.model_name),
        escape(&info.description),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>"#,
        escape(&info.model_identifier)
    );

    let used_units: BTreeSet<&str> = variables
        .iter()
        .filter_map(|v| match v.kind {
            crate::variable::VariableType::Real { unit, .. } => unit,
            _ => None,
        })
        .collect();
    if !used_units.is_empty() {
        let _ = writeln!(w, "  <UnitDefinitions>");
        for symbol in used_units {
            let b = units::base_unit(symbol).unwrap_or_default();
            let mut attrs = String::new();
            for (name, e) in [
                ("kg", b.kg),
                ("m", b.m),
                ("s", b.s),
                ("A", b.a),
                ("K", b.k),
                ("mol", b.mol),
                ("cd", b.cd),
                ("rad", b.rad),
            ] {
                if e != 0 {
                    let _ = write!(attrs, r#" {name}="{e}""#);
                }
            }
            let _ = writeln!(
                w,
                r#"    <Unit name="{}"><BaseUnit{attrs}/></Unit>"#,
                escape(symbol)
            );
        }
        let _ = writeln!(w, "  </UnitDefinitions>");
    }

    let _ = writeln!(w, "  <LogCategories>");
    for c in LogCategory::ALL {
        let _ = writeln!(
            w,
            r#"    <Category name="{}" description="{}"/>"#,
            c.name(),
            escape(c.description())
        );
    }
    let _ = writeln!(w, "  </LogCategories>");
    let _ = writeln!(
        w,
        r#"  <DefaultExperiment startTime="{:?}" stopTime="{:?}" stepSize="{:?}"/>"#,
        info.start_time, info.stop_time, info.step_size
    );

    let _ = writeln!(w, "  <ModelVariables>");
    for (vr, v) in variables.iter().enumerate() {
        let _ = writeln!(w, "    <!-- index {} -->", vr + 1);
        let mut attrs = format!(
            r#"name="{}" valueReference="{vr}" description="{}" causality="{}" variability="{}""#,
            escape(&v.name),
            escape(&v.description),
            v.causality_str(),
            v.variability_str()
        );
        if let Some(initial) = v.initial_str() {
            let _ = write!(attrs, r#" initial="{initial}""#);
        }
        let type_attrs: String = v
            .type_attributes()
            .into_iter()
            .map(|(k, value)| format!(r#" {k}="{}""#, escape(&value)))
            .collect();
        let _ = writeln!(
            w,
            r#"    <ScalarVariable {attrs}><{}{type_attrs}/></ScalarVariable>"#,
            v.kind.name()
        );
    }
    let _ = writeln!(w, "  </ModelVariables>");

    let index_of: HashMap<&str, usize> = variables
        .iter()
        .enumerate()
        .map(|(i, v)| (v.name.as_str(), i + 1))
        .collect();
    let _ = writeln!(w, "  <ModelStructure>");
    let outputs: Vec<(usize, &Variable)> = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i + 1, v))
        .collect();
    if !outputs.is_empty() {
        let _ = writeln!(w, "    <Outputs>");
        for (index, v) in &outputs {
            let mut deps: Vec<usize> = v.depends_on.iter().map(|n| index_of[n.as_str()]).collect();
            deps.sort_unstable();
            let deps: Vec<String> = deps.iter().map(usize::to_string).collect();
            let _ = writeln!(
                w,
                r#"      <Unknown index="{index}" dependencies="{}"/>"#,
                deps.join(" ")
            );
        }
        let _ = writeln!(w, "    </Outputs>");
    }
    // FMI 2.0 section 2.2.8: outputs with initial approx/calculated and all calculated
    // parameters. Without a `dependencies` attribute they depend on all knowns.
    let initial_unknowns: Vec<usize> = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            (v.causality == Causality::Output
                && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                || v.causality == Causality::CalculatedParameter
        })
        .map(|(i, _)| i + 1)
        .collect();
    if !initial_unknowns.is_empty() {
        let _ = writeln!(w, "    <InitialUnknowns>");
        for index in initial_unknowns {
            let _ = writeln!(w, r#"      <Unknown index="{index}"/>"#);
        }
        let _ = writeln!(w, "    </InitialUnknowns>");
    }
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    x
}
