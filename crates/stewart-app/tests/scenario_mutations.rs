//! Random mutations of the shipped scenarios: each gives a clear error naming
//! the file, or a scenario that runs (its first 0.2 s), never a panic or a
//! hang.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::mpsc;
use std::time::Duration;

use proptest::prelude::*;
use stewart_app::prelude::*;

/// Values a hostile or careless edit puts after a key's `=`.
const SPECIALS: [&str; 16] = [
    "nan",
    "inf",
    "-inf",
    "0",
    "-1",
    "1e308",
    "1e18",
    "-0.0",
    "1e-9",
    "\"x\"",
    "true",
    "[1, 2]",
    "\"../escape\"",
    "18446744073709551615",
    "\"\"",
    "{}",
];

fn shipped() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

/// The text with mutation `kind` applied to line `at` (modulo the lines).
fn mutate(text: &str, kind: u8, at: usize, other: usize, special: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let n = lines.len();
    let line = at % n;
    match kind {
        0 => {
            // Replace a value: the first line from `line` on that has one.
            if let Some(l) = (0..n)
                .map(|k| (line + k) % n)
                .find(|k| lines[*k].contains('='))
            {
                let key = lines[l].split('=').next().unwrap().to_owned();
                lines[l] = format!("{key}= {special}");
            }
        }
        1 => {
            lines.remove(line);
        }
        2 => {
            let copy = lines[line].clone();
            lines.insert(line, copy);
        }
        3 => lines.swap(line, other % n),
        _ => lines.truncate(line),
    }
    lines.join("\n")
}

/// Parses `text` as if read from `path` and runs its first 0.2 s, on a
/// thread; fails on a panic or after 60 s.
fn parse_and_run(path: PathBuf, text: String, out: PathBuf) -> Result<(), String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let result = Scenario::parse(&path, &text).and_then(|mut s| {
            s.duration = s.duration.min(0.2);
            run_scenario(&s, &out, &AtomicBool::new(false), &mut RunHooks::default()).map(|_| ())
        });
        let _ = tx.send(result.map_err(|e| format!("{e:#}")));
    });
    rx.recv_timeout(Duration::from_secs(60))
        .expect("parsing and a 0.2 s run return within 60 s without panicking")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn a_mutated_scenario_runs_or_is_refused_naming_the_file(
        file in any::<usize>(),
        kind in 0u8..5,
        at in any::<usize>(),
        other in any::<usize>(),
        special in proptest::sample::select(SPECIALS.to_vec()),
    ) {
        let files = shipped();
        let path = files[file % files.len()].clone();
        let text = mutate(&std::fs::read_to_string(&path).unwrap(), kind, at, other, special);
        let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("scenario-mutations");
        if let Err(message) = parse_and_run(path.clone(), text, out) {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            prop_assert!(message.contains(&name), "{}", message);
        }
    }
}
