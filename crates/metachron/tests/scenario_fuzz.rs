//! The scenario reader against arbitrary input: random and mutated TOML gives a scenario or
//! an error, never a panic, through parsing (`Scenario::from_toml`), the time grid and name
//! resolution against real FMUs' variable tables (`Scenario::resolve`).
//!
//! The inputs: every example scenario, the embedded default (also with `[output] variables`
//! patterns) and the oscillator-damper pair, mutated (a value replaced by an extreme or
//! ill-typed one, a key by another known key, lines dropped, duplicated or swapped, bytes
//! flipped, inserted or cut off), and documents made of random known keys, table headers and
//! values. `METACHRON_FUZZ_CASES` sets the
//! number of cases (default below: a few seconds in a release build); the generator is
//! seeded, so a failure repeats, and the failing input is printed.

mod common;

use std::collections::HashMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use metachron::Scenario;
use metachron::loader::FmuArchive;
use metachron::slave::SlaveDescription;

const DEFAULT_CASES: u64 = 20_000;

/// SplitMix64.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
}

const KEYS: &[&str] = &[
    "name",
    "start_time",
    "stop_time",
    "step",
    "auto_connect",
    "algorithm",
    "order",
    "tolerance",
    "max_iterations",
    "stall_iterations",
    "on_discard",
    "min_step",
    "initial_relaxation",
    "max_relaxation",
    "max_columns",
    "reused_windows",
    "filter",
    "filter_limit",
    "scaling",
    "path",
    "parameters",
    "logging",
    "random_phases",
    "seed",
    "from",
    "to",
    "variables",
    "every",
    "progress_interval",
    "x",
    "\"cilium[1].phi\"",
];

const HEADERS: &[&str] = &[
    "[coupling]",
    "[[fmu]]",
    "[[connection]]",
    "[output]",
    "[coupling.scaling]",
    "[fmu.parameters]",
    "[fmu]",
    "[[coupling]]",
    "[output.variables]",
    "[]",
    "[[",
];

const VALUES: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "-0.0",
    "0",
    "1",
    "-1",
    "0.5",
    "1e308",
    "1e-320",
    "5e-324",
    "2147483648",
    "-2147483649",
    "9223372036854775807",
    "-9223372036854775808",
    "true",
    "false",
    "\"\"",
    "\"a.b\"",
    "\"x y\"",
    "\"oscillator\"",
    "\"oscillator.x\"",
    "\"damper.F\"",
    "\"cilia.cilium[1].r[1,1]\"",
    "\"aitken\"",
    "\"iqn-ils\"",
    "\"jacobi\"",
    "\"gauss-seidel\"",
    "\"halve\"",
    "\"qr2\"",
    "\"../../../../../../etc/passwd\"",
    "\"/dev/null\"",
    "\"\\u0000\"",
    "\"\u{202e}\"",
    "[]",
    "[[]]",
    "[1, \"a\", true]",
    "[\"oscillator\", \"oscillator\"]",
    "[\"cilia.cilium[*].r[*,1]\", \"cilia.cilium[1].phase\", \"cilia.cilium[*].phase\"]",
    "[\"fluid.cilium[*].f[*,*]\", \"cilia.cilium[*].phse\"]",
    "[\"cilia.cilium[*\", \"cilia.*\", \"cilia.cilium[*1].r[,*]\"]",
    "[\"nobody\"]",
    "{}",
    "{ seed = -1 }",
    "{ seed = 18446744073709551615 }",
    "{ m = nan, k = -1 }",
    "{ x = { y = 1 } }",
    "1979-05-27T07:32:00Z",
    "'''multi\nline'''",
];

/// The seed documents (those of `examples/scenarios` last).
fn corpus() -> Vec<String> {
    let mut texts = vec![
        // FMU paths relative to the working directory: the repository root, not the base
        // of the others.
        metachron::scenario::DEFAULT_SCENARIO.replace("\"target/fmu/", "\"../../target/fmu/"),
        // The same, recording through `[output] variables` patterns (on one line, so that
        // the value mutations reach them).
        format!(
            "{}[output]\nvariables = [\"fluid.flux_y\", \"cilia.cilium[*].phase\", \"cilia.cilium[*].r[*,1]\", \"cilia.cilium[1].r[*,2]\"]\n",
            metachron::scenario::DEFAULT_SCENARIO
                .replace("\"target/fmu/", "\"../../target/fmu/")
                .split("[output]")
                .next()
                .unwrap()
        ),
        common::pair_scenario("aitken", 0.01, 1.0, "tolerance = 1e-9"),
        common::pair_scenario("iqn-ils", 0.01, 1.0, "max_columns = 3"),
        common::pair_scenario(
            "gauss-seidel",
            0.01,
            1.0,
            "order = [\"damper\", \"oscillator\"]\n\n[output]\nvariables = [\"oscillator.x\", \"damper.c\"]\nevery = 3",
        ),
    ];
    let dir = common::repo_root().join("examples/scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 5, "the example scenarios");
    texts.extend(files.iter().map(|f| std::fs::read_to_string(f).unwrap()));
    texts
}

/// One mutation of `text`.
fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    if lines.is_empty() {
        lines.push(String::new());
    }
    match rng.below(9) {
        // A value replaced.
        0..=2 => {
            let assignments: Vec<usize> = (0..lines.len())
                .filter(|&i| lines[i].contains('='))
                .collect();
            if let Some(&i) = assignments.get(rng.below(assignments.len())) {
                let key = lines[i].split('=').next().unwrap_or("").to_owned();
                lines[i] = format!("{key}= {}", rng.pick(VALUES));
            }
        }
        // A key replaced.
        3 => {
            let i = rng.below(lines.len());
            if let Some((_, value)) = lines[i].clone().split_once('=') {
                lines[i] = format!("{} ={value}", rng.pick(KEYS));
            }
        }
        // A line inserted.
        4 => {
            let i = rng.below(lines.len() + 1);
            let line = if rng.below(3) == 0 {
                rng.pick(HEADERS).to_owned()
            } else {
                format!("{} = {}", rng.pick(KEYS), rng.pick(VALUES))
            };
            lines.insert(i, line);
        }
        // A line dropped, duplicated or swapped with another.
        5 => {
            let (i, j) = (rng.below(lines.len()), rng.below(lines.len()));
            match rng.below(3) {
                0 => {
                    lines.remove(i);
                }
                1 => {
                    let line = lines[i].clone();
                    lines.insert(j, line);
                }
                _ => lines.swap(i, j),
            }
        }
        // Bytes flipped, inserted or cut off.
        _ => {
            let mut bytes = lines.join("\n").into_bytes();
            if bytes.is_empty() {
                bytes.push(b'=');
            }
            match rng.below(3) {
                0 => {
                    let i = rng.below(bytes.len());
                    bytes[i] ^= 1 << rng.below(8);
                }
                1 => {
                    let i = rng.below(bytes.len() + 1);
                    const INSERTED: &[u8] = b"=[]{}\"'.,#\n\\ 0e-";
                    let b = INSERTED[rng.below(INSERTED.len())];
                    bytes.insert(i, b);
                }
                _ => bytes.truncate(rng.below(bytes.len() + 1)),
            }
            return String::from_utf8_lossy(&bytes).into_owned();
        }
    }
    lines.join("\n")
}

/// A document of random known keys, headers and values.
fn generate(rng: &mut Rng) -> String {
    let mut text = String::new();
    for _ in 0..rng.below(24) {
        if rng.below(4) == 0 {
            text.push_str(rng.pick(HEADERS));
        } else {
            text.push_str(&format!("{} = {}", rng.pick(KEYS), rng.pick(VALUES)));
        }
        text.push('\n');
    }
    text
}

/// The variable tables of the FMUs the corpus names, by file name.
fn descriptions() -> HashMap<String, SlaveDescription> {
    [
        "Oscillator",
        "Damper",
        "Filament",
        "Rft",
        "FilamentPassive",
        "Counter",
    ]
    .iter()
    .map(|name| {
        let archive = FmuArchive::open(&common::fmu(name)).unwrap();
        (format!("{name}.fmu"), archive.description().clone())
    })
    .collect()
}

/// Parses `text`, and on success walks the time grid and resolves the names when every FMU
/// is known. Returns whether it parsed.
fn exercise(text: &str, tables: &HashMap<String, SlaveDescription>) -> bool {
    let base = common::repo_root().join("examples/scenarios");
    let Ok(scenario) = Scenario::from_toml(text, Path::new("fuzz.toml"), &base) else {
        return false;
    };
    let n = scenario.communication_points();
    assert!(n >= 1, "at least one step: {n}");
    for k in [0, 1, n / 2, n.saturating_sub(1), n] {
        let t = scenario.time_at(k);
        assert!(
            t.is_finite() && t >= scenario.start_time && t <= scenario.stop_time,
            "time_at({k}) = {t}"
        );
    }
    let described: Option<Vec<&SlaveDescription>> = scenario
        .fmus
        .iter()
        .map(|f| {
            let name = f.path.file_name()?.to_string_lossy().into_owned();
            tables.get(&name)
        })
        .collect();
    if let Some(d) = described {
        let _ = scenario.resolve(&d);
    }
    true
}

#[test]
fn arbitrary_scenario_text_gives_an_error_never_a_panic() {
    let cases: u64 = std::env::var("METACHRON_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(DEFAULT_CASES);
    let corpus = corpus();
    let tables = descriptions();
    for text in &corpus {
        assert!(
            exercise(text, &tables),
            "a seed document must parse:\n{text}"
        );
    }
    let mut rng = Rng(0x5ce7_a110);
    let (mut parsed, mut refused) = (0u64, 0u64);
    for case in 0..cases {
        let text = if case % 5 == 4 {
            generate(&mut rng)
        } else {
            let mut text = corpus[rng.below(corpus.len())].clone();
            for _ in 0..1 + rng.below(3) {
                text = mutate(&mut rng, &text);
            }
            text
        };
        match catch_unwind(AssertUnwindSafe(|| exercise(&text, &tables))) {
            Ok(true) => parsed += 1,
            Ok(false) => refused += 1,
            Err(_) => panic!("case {case} panicked on this input:\n{text}"),
        }
    }
    eprintln!("{cases} cases: {parsed} parsed, {refused} refused");
    // The mutations must reach past the TOML reader into the checks, and the checks must
    // refuse most of them.
    assert!(parsed > cases / 20, "{parsed} of {cases} parsed");
    assert!(refused > cases / 2, "{refused} of {cases} refused");
}

/// Found by the fuzzer: a step longer than the span gave zero steps (the run never reached
/// `stop_time`).
#[test]
fn a_step_longer_than_the_span_is_one_step_to_the_stop_time() {
    let text = common::pair_scenario("jacobi", 2147483648.0, 1.0, "");
    let scenario = Scenario::from_toml(&text, Path::new("long.toml"), Path::new("/")).unwrap();
    assert_eq!(scenario.communication_points(), 1);
    assert_eq!(scenario.time_at(0), 0.0);
    assert_eq!(scenario.time_at(1), 1.0);
    let text = common::pair_scenario("jacobi", 0.25, 1.0, "");
    let scenario = Scenario::from_toml(&text, Path::new("whole.toml"), Path::new("/")).unwrap();
    assert_eq!(
        scenario.communication_points(),
        4,
        "a whole number of steps"
    );
}
