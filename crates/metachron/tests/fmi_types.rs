//! Every FMI type but String, for any FMU: Integer, Boolean and Enumeration outputs reach
//! `results.csv` (as integers, Booleans as 0 and 1), and connections between outputs and
//! inputs of the same type work; mismatched types and strong coupling of discrete inputs are
//! refused with the key.

mod common;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use metachron::slave::VariableType;
use metachron::{RunOptions, Scenario, Simulation, run_to_dir};

/// `Counter.fmu` with its Integer output `phase` and Integer input `increment` declared as
/// Enumerations of type `Phase` (items 1, 2, 3): the binary serves them through
/// `fmi2GetInteger` / `fmi2SetInteger`, as FMI 2.0 exchanges Enumerations.
fn enumeration_counter(dir: &Path) -> PathBuf {
    let bytes = std::fs::read(common::fmu("Counter")).unwrap();
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
    let path = dir.join("CounterEnumeration.fmu");
    let mut out = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).unwrap();
        let name = entry.name().unwrap().into_owned();
        let mut data = Vec::new();
        entry.read_to_end(&mut data).unwrap();
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(data).unwrap();
            let edits = [
                (
                    "  <LogCategories>",
                    "  <TypeDefinitions>\n    <SimpleType name=\"Phase\"><Enumeration><Item name=\"one\" value=\"1\"/><Item name=\"two\" value=\"2\"/><Item name=\"three\" value=\"3\"/></Enumeration></SimpleType>\n  </TypeDefinitions>\n  <LogCategories>",
                ),
                (
                    "variability=\"discrete\"><Integer start=\"1\"/>",
                    "variability=\"discrete\"><Enumeration declaredType=\"Phase\" start=\"1\"/>",
                ),
                (
                    "<Integer min=\"1\" max=\"3\"/>",
                    "<Enumeration declaredType=\"Phase\"/>",
                ),
            ];
            let mut edited = xml.clone();
            for (from, to) in edits {
                assert_eq!(edited.matches(from).count(), 1, "{from} in Counter.xml");
                edited = edited.replace(from, to);
            }
            data = edited.into_bytes();
        }
        out.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        out.write_all(&data).unwrap();
    }
    out.finish().unwrap();
    let archive = metachron::loader::FmuArchive::open(&path).unwrap();
    for name in ["phase", "increment"] {
        let (_, v) = archive.description().variable(name).unwrap();
        assert_eq!(v.variable_type, VariableType::Enumeration, "{name}");
    }
    path
}

/// Instances `a` and `b` of the Enumeration variant, `c` of the plain counter:
/// `a.phase -> b.increment` (Enumeration), `b.count -> c.increment` (Integer),
/// `a.even -> c.enabled` (Boolean).
fn scenario(dir: &Path, algorithm: &str, extra_connection: &str) -> PathBuf {
    let enumeration = enumeration_counter(dir);
    let text = format!(
        r#"
stop_time = 3.0
step = 0.25

[coupling]
algorithm = "{algorithm}"

[[fmu]]
name = "a"
path = "{enumeration}"

[[fmu]]
name = "b"
path = "{enumeration}"

[[fmu]]
name = "c"
path = "{counter}"

[[connection]]
from = "a.phase"
to = "b.increment"

[[connection]]
from = "b.count"
to = "c.increment"

[[connection]]
from = "a.even"
to = "c.enabled"
{extra_connection}
"#,
        enumeration = enumeration.display(),
        counter = common::fmu("Counter").display(),
    );
    let path = dir.join("counters.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn integer_boolean_and_enumeration_outputs_are_recorded_and_connected() {
    let dir = tempfile::tempdir().unwrap();
    let file = scenario(dir.path(), "jacobi", "");
    let out = dir.path().join("out");
    run_to_dir(
        Scenario::from_file(&file).unwrap(),
        &out,
        &RunOptions::default(),
    )
    .expect("runs");
    let text = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let columns = ["count", "even", "phase", "x"];
    for instance in ["a", "b", "c"] {
        for c in columns {
            assert!(
                header.contains(&format!("{instance}.{c}").as_str()),
                "{instance}.{c} in {header:?}"
            );
        }
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 13, "12 steps of 0.25 s and the start");
    let at = |row: &[&str], column: &str| -> String {
        let k = header.iter().position(|h| *h == column).unwrap();
        row[k].to_owned()
    };

    // Jacobi: every instance steps from t_k with the outputs of t_k. a counts 1 per step;
    // b adds a's phase (count mod 3 + 1) of t_k; c adds b's count of t_k when a's count of
    // t_k is even.
    let (mut a, mut b, mut c) = (0i64, 0i64, 0i64);
    for (n, row) in rows.iter().enumerate() {
        assert_eq!(at(row, "time").parse::<f64>().unwrap(), 0.25 * n as f64);
        for (name, count) in [("a", a), ("b", b), ("c", c)] {
            assert_eq!(
                at(row, &format!("{name}.count")),
                count.to_string(),
                "{name}.count at step {n}"
            );
            assert_eq!(
                at(row, &format!("{name}.even")),
                if count % 2 == 0 { "1" } else { "0" },
                "{name}.even at step {n}"
            );
            assert_eq!(
                at(row, &format!("{name}.phase")),
                (count % 3 + 1).to_string(),
                "{name}.phase at step {n}"
            );
            assert_eq!(
                at(row, &format!("{name}.x")),
                format!("{:?}", count as f64),
                "{name}.x at step {n}"
            );
        }
        let (a0, b0) = (a, b);
        a += 1;
        b += a0 % 3 + 1;
        if a0 % 2 == 0 {
            c += b0;
        }
    }
    assert_eq!(at(&rows[12], "c.count"), "56", "0 + 3 + 7 + 12 + 15 + 19");
}

fn refusal(file: &Path) -> String {
    let scenario = Scenario::from_file(file).unwrap();
    match Simulation::new(scenario) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn mismatched_types_and_strong_coupling_of_discrete_inputs_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let file = scenario(
        dir.path(),
        "jacobi",
        "[[connection]]\nfrom = \"c.count\"\nto = \"a.enabled\"\n",
    );
    let message = refusal(&file);
    assert!(
        message.contains("connection[3].to")
            && message.contains("an input of the type of `c.count` (Integer)")
            && message.contains("Boolean `a.enabled`"),
        "{message}"
    );

    let file = scenario(dir.path(), "iqn-ils", "");
    let message = refusal(&file);
    assert!(
        message.contains("coupling.algorithm")
            && message.contains("strong coupling relaxes Real inputs only")
            && message.contains("`iqn-ils`"),
        "{message}"
    );
}
