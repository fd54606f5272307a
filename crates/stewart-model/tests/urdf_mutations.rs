//! Random mutations of the reference rig's URDF: the loader gives a geometry
//! with finite figures or an error naming the file, never a panic or a hang.

mod common;

use std::path::Path;
use std::sync::mpsc;
use std::time::Duration;

use proptest::prelude::*;

/// Values a hostile or careless edit puts into an attribute.
const SPECIALS: [&str; 14] = [
    "NaN", "inf", "-inf", "0", "-1", "1e308", "-1e308", "1e-320", "", "abc", "0 0", "1 2 3 4",
    "0 0 0", "platform",
];

/// The byte ranges of every attribute value (between quotes).
fn attribute_values(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut open = None;
    for (i, c) in text.char_indices() {
        if c == '"' {
            match open.take() {
                None => open = Some(i + 1),
                Some(start) => out.push((start, i)),
            }
        }
    }
    out
}

/// The text with mutation `kind` applied at `at` (taken modulo what it
/// indexes), using `special` for replaced values.
fn mutate(text: &str, kind: u8, at: usize, other: usize, special: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let line = at % lines.len();
    match kind {
        0 => {
            let values = attribute_values(text);
            let (from, to) = values[at % values.len()];
            format!("{}{special}{}", &text[..from], &text[to..])
        }
        1 => {
            let mut l = lines.clone();
            l.remove(line);
            l.join("\n")
        }
        2 => {
            let mut l = lines.clone();
            l.insert(line, lines[line]);
            l.join("\n")
        }
        3 => {
            let mut l = lines.clone();
            l.swap(line, other % lines.len());
            l.join("\n")
        }
        _ => {
            let mut cut = at % text.len();
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            text[..cut].to_owned()
        }
    }
}

/// Loads `text` on a thread, failing on a panic or after 20 s.
fn load_bounded(text: String) -> Result<stewart_model::geometry::Geometry, String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let result = stewart_model::urdf::load_str(&text, Path::new("mutated.urdf"));
        let _ = tx.send(result.map_err(|e| e.to_string()));
    });
    rx.recv_timeout(Duration::from_secs(20))
        .expect("the loader returns within 20 s without panicking")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn a_mutated_urdf_loads_or_is_refused_naming_the_file(
        kind in 0u8..5,
        at in any::<usize>(),
        other in any::<usize>(),
        special in proptest::sample::select(SPECIALS.to_vec()),
    ) {
        let text = mutate(&common::reference_rig_text(), kind, at, other, special);
        match load_bounded(text) {
            Ok(g) => {
                for leg in &g.legs {
                    prop_assert!(leg.base_anchor.iter().chain(leg.platform_anchor.iter()).all(|v| v.is_finite()));
                    prop_assert!(leg.length_min.is_finite() && leg.length_max > leg.length_min);
                }
                prop_assert!(g.platform.mass.is_finite() && g.payload.mass.is_finite());
            }
            Err(message) => prop_assert!(message.starts_with("mutated.urdf"), "{}", message),
        }
    }
}
