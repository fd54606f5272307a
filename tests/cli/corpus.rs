//! The corpus of bad input in `tests/corpus/`: every malformed scenario, pose
//! file, rig model and command line there must exit 2, before anything runs,
//! with the message its case names.

use std::path::{Path, PathBuf};

use crate::util::{assert_exit, reference_rig, stderr, stewart, temp_dir};

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus")
}

/// The `# expect: …` line of a corpus scenario.
fn expectation(text: &str, path: &Path) -> String {
    text.lines()
        .find_map(|l| l.strip_prefix("# expect: "))
        .unwrap_or_else(|| panic!("{}: no `# expect:` line", path.display()))
        .to_owned()
}

/// Checks that `args` exit 2 with `expect` in the message and wrote no
/// outputs into `out`.
fn refused(case: &str, args: &[&str], expect: &str, out: &Path) {
    let o = stewart(args);
    let message = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{case}: {message}");
    assert!(
        message.contains(expect),
        "{case}: expected {expect:?} in {message}"
    );
    assert!(!message.contains("panicked"), "{case}: {message}");
    let written = std::fs::read_dir(out).map_or(0, |d| d.count());
    assert_eq!(written, 0, "{case}: wrote outputs before refusing");
}

#[test]
fn every_malformed_scenario_and_pose_file_is_refused_with_its_message() {
    let mut cases: Vec<PathBuf> = std::fs::read_dir(corpus().join("scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    cases.sort();
    assert!(cases.len() >= 20, "{} cases", cases.len());
    for path in cases {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let out = temp_dir(&format!("corpus-scenario-{name}"));
        let text = std::fs::read_to_string(&path).unwrap();
        let expect = expectation(&text, &path);
        let p = path.to_str().unwrap();
        refused(
            &name,
            &["run", p, "--out", out.to_str().unwrap()],
            &expect,
            &out,
        );
        // The message names the file.
        let o = stewart(&["run", p, "--out", out.to_str().unwrap()]);
        assert!(
            stderr(&o).contains(&format!("{name}.toml")),
            "{name}: {}",
            stderr(&o)
        );
    }
}

#[derive(Debug)]
struct Case {
    name: String,
    fields: toml::Table,
}

fn cases(file: &str) -> Vec<Case> {
    let text = std::fs::read_to_string(corpus().join(file)).unwrap();
    let table: toml::Table = text.parse().unwrap();
    table["case"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            let fields = c.as_table().unwrap().clone();
            Case {
                name: fields["name"].as_str().unwrap().to_owned(),
                fields,
            }
        })
        .collect()
}

impl Case {
    fn get(&self, key: &str) -> &str {
        self.fields[key].as_str().unwrap()
    }
}

#[test]
fn every_malformed_rig_model_is_refused_naming_the_link_or_joint() {
    let reference = std::fs::read_to_string(reference_rig()).unwrap();
    let dir = temp_dir("corpus-urdf");
    let cases = cases("urdf.toml");
    assert!(cases.len() >= 15);
    for case in &cases {
        let from = case.get("replace");
        assert!(
            reference.contains(from),
            "{}: `replace` not in the URDF",
            case.name
        );
        let path = dir.join(format!("{}.urdf", case.name));
        std::fs::write(&path, reference.replacen(from, case.get("with"), 1)).unwrap();
        let o = stewart(&["workspace", "--model", path.to_str().unwrap()]);
        let message = stderr(&o);
        assert_exit(&o, 2);
        assert!(
            message.contains(case.get("expect"))
                && message.contains(&format!("{}.urdf", case.name)),
            "{}: expected {:?} in {message}",
            case.name,
            case.get("expect")
        );
    }
}

#[test]
fn every_bad_command_line_is_refused_naming_the_flag() {
    let sine = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/short-sine.toml");
    for case in cases("flags.toml") {
        let out = temp_dir(&format!("corpus-flags-{}", case.name));
        std::fs::remove_dir(&out).unwrap();
        let args: Vec<String> = case.fields["args"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| {
                a.as_str()
                    .unwrap()
                    .replace("{sine}", sine.to_str().unwrap())
                    .replace("{corpus}", corpus().to_str().unwrap())
                    .replace("{out}", out.to_str().unwrap())
            })
            .collect();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        refused(&case.name, &args, case.get("expect"), &out);
    }
}
