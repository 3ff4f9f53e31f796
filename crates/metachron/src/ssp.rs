//! Writes the coupled system as an SSP 1.0 archive (`SystemStructure.ssd` and
//! `resources/*.fmu`) with the connections and the parameter values, for other tools (e.g.
//! `fmpy.ssp.simulate_ssp`) to run.
//!
//! Each component lists its outputs and its connected inputs (but Strings) as connectors (an input
//! connector without a connection is not valid for every SSP importer, so unconnected inputs
//! keep their start values and are left out). Parameter values are bound inline as an
//! `ssv:ParameterSet` whose names are relative to the component.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::fs::File;
use std::io::{self, Write};
use std::path::Path;

use crate::scenario::{Scenario, StartValue, SystemPlan};
use crate::slave::{Causality, SlaveDescription, VariableType};

/// Writes `path` (an `.ssp` file).
pub fn write_ssp(
    path: &Path,
    scenario: &Scenario,
    plan: &SystemPlan,
    descriptions: &[&SlaveDescription],
) -> io::Result<()> {
    // One resource per distinct FMU file, names made unique.
    let mut sources: Vec<String> = Vec::with_capacity(scenario.fmus.len());
    let mut by_path: HashMap<&Path, String> = HashMap::new();
    let mut resources: Vec<(String, &Path)> = Vec::new();
    for fmu in &scenario.fmus {
        let source = match by_path.get(fmu.path.as_path()) {
            Some(s) => s.clone(),
            None => {
                let stem = fmu
                    .path
                    .file_name()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_else(|| "model.fmu".to_owned());
                let mut name = format!("resources/{stem}");
                let mut k = 1;
                while resources.iter().any(|(n, _)| *n == name) {
                    name = format!("resources/{k}_{stem}");
                    k += 1;
                }
                resources.push((name.clone(), &fmu.path));
                by_path.insert(&fmu.path, name.clone());
                name
            }
        };
        sources.push(source);
    }

    let ssd = system_structure(scenario, plan, descriptions, &sources);
    let file = File::create(path)?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let zip_err = |e: zip::result::ZipError| io::Error::other(e.to_string());
    zip.start_file("SystemStructure.ssd", options)
        .map_err(zip_err)?;
    zip.write_all(ssd.as_bytes())?;
    let stored =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for (name, fmu) in &resources {
        zip.start_file(name.as_str(), stored).map_err(zip_err)?;
        io::copy(&mut File::open(fmu)?, &mut zip)?;
    }
    zip.finish().map_err(zip_err)?;
    Ok(())
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The `SystemStructure.ssd` text.
fn system_structure(
    scenario: &Scenario,
    plan: &SystemPlan,
    descriptions: &[&SlaveDescription],
    sources: &[String],
) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{}" generationTool="metachron {}">"#,
        escape(&scenario.name),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(x, r#"  <ssd:System name="{}">"#, escape(&scenario.name));
    let _ = writeln!(x, "    <ssd:Elements>");
    for (i, name) in plan.instances.iter().enumerate() {
        let d = descriptions[i];
        let _ = writeln!(
            x,
            r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="{}">"#,
            escape(name),
            escape(&sources[i])
        );
        let _ = writeln!(x, "        <ssd:Connectors>");
        let mut connected = vec![false; d.variables.len()];
        for c in plan.connections.iter().filter(|c| c.to.instance == i) {
            connected[c.to.variable] = true;
        }
        for (j, v) in d.variables.iter().enumerate() {
            let connected_input = v.causality == Causality::Input && connected[j];
            let output = v.causality == Causality::Output;
            // SSP 1.0 connectors may omit their type (then the component's applies): so do
            // Enumerations, whose type element would need a declared ssc:Enumeration.
            let kind = match v.variable_type {
                VariableType::Real => "<ssc:Real/>",
                VariableType::Integer => "<ssc:Integer/>",
                VariableType::Boolean => "<ssc:Boolean/>",
                VariableType::Enumeration => "",
                VariableType::String => continue,
            };
            if !(connected_input || output) {
                continue;
            }
            let _ = writeln!(
                x,
                r#"          <ssd:Connector name="{}" kind="{}">{kind}</ssd:Connector>"#,
                escape(&v.name),
                v.causality
            );
        }
        let _ = writeln!(x, "        </ssd:Connectors>");
        let values: Vec<_> = plan
            .start_values
            .iter()
            .filter(|(r, _)| r.instance == i)
            .collect();
        if !values.is_empty() {
            let _ = writeln!(x, "        <ssd:ParameterBindings>");
            let _ = writeln!(x, "          <ssd:ParameterBinding>");
            let _ = writeln!(x, "            <ssd:ParameterValues>");
            let _ = writeln!(
                x,
                r#"              <ssv:ParameterSet version="1.0" name="{}">"#,
                escape(name)
            );
            let _ = writeln!(x, "                <ssv:Parameters>");
            for (r, value) in values {
                let (kind, text) = match value {
                    StartValue::Real(v) => ("Real", format!("{v:?}")),
                    StartValue::Integer(v) => ("Integer", v.to_string()),
                    StartValue::Boolean(v) => ("Boolean", v.to_string()),
                    StartValue::String(v) => ("String", v.clone()),
                };
                let _ = writeln!(
                    x,
                    r#"                  <ssv:Parameter name="{}"><ssv:{kind} value="{}"/></ssv:Parameter>"#,
                    escape(&d.variables[r.variable].name),
                    escape(&text)
                );
            }
            let _ = writeln!(x, "                </ssv:Parameters>");
            let _ = writeln!(x, "              </ssv:ParameterSet>");
            let _ = writeln!(x, "            </ssd:ParameterValues>");
            let _ = writeln!(x, "          </ssd:ParameterBinding>");
            let _ = writeln!(x, "        </ssd:ParameterBindings>");
        }
        let _ = writeln!(x, "      </ssd:Component>");
    }
    let _ = writeln!(x, "    </ssd:Elements>");
    if !plan.connections.is_empty() {
        let _ = writeln!(x, "    <ssd:Connections>");
        for c in &plan.connections {
            let _ = writeln!(
                x,
                r#"      <ssd:Connection startElement="{}" startConnector="{}" endElement="{}" endConnector="{}"/>"#,
                escape(&plan.instances[c.from.instance]),
                escape(&descriptions[c.from.instance].variables[c.from.variable].name),
                escape(&plan.instances[c.to.instance]),
                escape(&descriptions[c.to.instance].variables[c.to.variable].name)
            );
        }
        let _ = writeln!(x, "    </ssd:Connections>");
    }
    let _ = writeln!(x, "  </ssd:System>");
    let _ = writeln!(
        x,
        r#"  <ssd:DefaultExperiment startTime="{:?}" stopTime="{:?}"/>"#,
        scenario.start_time, scenario.stop_time
    );
    let _ = writeln!(x, "</ssd:SystemStructureDescription>");
    x
}
