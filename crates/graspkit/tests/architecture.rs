//! The shape of the workspace, checked: `docs/architecture.md`'s crate graph is the one the
//! `Cargo.toml` files declare and is layered (a crate uses only crates above it in the
//! table); no source file is over 600 lines and no function over 120; the front ends build
//! no JSON by hand; no crate but spatial names parry's pose type.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `graspkit-x` → `x`, `graspkit` → `graspkit`.
fn short(name: &str) -> String {
    name.strip_prefix("graspkit-").unwrap_or(name).to_string()
}

/// The documented graph: crate → dependencies, in the table's order.
fn documented() -> Vec<(String, Vec<String>)> {
    let text = std::fs::read_to_string(root().join("docs/architecture.md")).unwrap();
    let section = text
        .split("## Crate graph")
        .nth(1)
        .expect("a '## Crate graph' section");
    section
        .lines()
        .take_while(|l| !l.starts_with("## "))
        .filter(|l| l.starts_with("| `"))
        .map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            let name = short(cells[1].trim_matches('`'));
            let deps = match cells[3] {
                "—" | "" => vec![],
                d => d.split(',').map(|s| s.trim().to_string()).collect(),
            };
            (name, deps)
        })
        .collect()
}

/// The graspkit crates in a manifest's `[dependencies]` (not dev- or build-).
fn declared(manifest: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(manifest).unwrap();
    let mut in_deps = false;
    let mut deps = Vec::new();
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_deps = line == "[dependencies]";
            continue;
        }
        let name = line.split(['.', ' ', '=']).next().unwrap_or("");
        if in_deps && (name == "graspkit" || name.starts_with("graspkit-")) {
            deps.push(short(name));
        }
    }
    deps.sort();
    deps
}

/// The crate folders and their package names.
fn crates() -> BTreeMap<String, PathBuf> {
    let mut out = BTreeMap::new();
    for entry in std::fs::read_dir(root().join("crates")).unwrap() {
        let dir = entry.unwrap().path();
        let manifest = dir.join("Cargo.toml");
        let Ok(text) = std::fs::read_to_string(&manifest) else {
            continue;
        };
        let name = text
            .lines()
            .find_map(|l| l.strip_prefix("name = \""))
            .and_then(|l| l.strip_suffix('"'))
            .unwrap();
        out.insert(short(name), manifest);
    }
    out
}

#[test]
fn the_documented_crate_graph_is_the_real_one_and_layered() {
    let doc = documented();
    let real = crates();
    let listed: Vec<&String> = doc.iter().map(|(n, _)| n).collect();
    let mut names: Vec<&String> = real.keys().collect();
    names.sort();
    let mut sorted = listed.clone();
    sorted.sort();
    assert_eq!(
        sorted, names,
        "the table lists other crates than crates/ holds"
    );
    for (i, (name, deps)) in doc.iter().enumerate() {
        let mut documented = deps.clone();
        documented.sort();
        assert_eq!(
            declared(&real[name]),
            documented,
            "{name}: Cargo.toml vs docs/architecture.md"
        );
        for d in deps {
            let at = doc.iter().position(|(n, _)| n == d).unwrap();
            assert!(at < i, "{name} uses {d}, which comes after it: not layered");
        }
    }
}

/// Every tracked `.rs` file under `crates/`.
fn sources() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() && p.file_name().is_some_and(|n| n != "target") {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    walk(&root().join("crates"), &mut out);
    out
}

/// Functions over 120 lines, by their first line (1-based) and length: a `fn` line and the
/// first `}` at its indentation after it (rustfmt's layout).
fn long_functions(text: &str) -> Vec<(usize, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let body = l.trim_start();
        let indent = &l[..l.len() - body.len()];
        let rest = ["pub(crate) ", "pub(super) ", "pub ", ""]
            .iter()
            .find_map(|p| body.strip_prefix(p))
            .unwrap_or(body);
        let rest = rest.strip_prefix("async ").unwrap_or(rest);
        if !rest.starts_with("fn ") {
            continue;
        }
        let close = format!("{indent}}}");
        if let Some(end) = lines[i + 1..].iter().position(|m| *m == close) {
            let n = end + 2;
            if n > 120 {
                out.push((i + 1, n));
            }
        }
    }
    out
}

#[test]
fn long_functions_are_found() {
    let body = "    x();\n".repeat(130);
    let text = format!("fn short() {{\n}}\n\npub fn long() {{\n{body}}}\n");
    assert_eq!(long_functions(&text), vec![(4, 132)]);
}

#[test]
fn files_and_functions_are_short_front_ends_build_no_json_and_one_crate_names_the_pose() {
    let mut problems = Vec::new();
    for path in sources() {
        let text = std::fs::read_to_string(&path).unwrap();
        let rel = path
            .strip_prefix(root())
            .unwrap_or(&path)
            .display()
            .to_string();
        let lines = text.lines().count();
        if lines > 600 {
            problems.push(format!("{rel}: {lines} lines (at most 600)"));
        }
        let front_end = ["crates/cli/src", "crates/service/src", "crates/viewer/src"]
            .iter()
            .any(|f| rel.contains(f));
        if front_end && text.contains("json!(") {
            problems.push(format!("{rel}: builds JSON by hand (json!)"));
        }
        problems.extend(
            long_functions(&text)
                .into_iter()
                .map(|(line, n)| format!("{rel}:{line}: a function of {n} lines (at most 120)")),
        );
        if text.contains(concat!("parry3d_f64::math::", "Pose")) {
            problems.push(format!(
                "{rel}: names parry's Pose (use graspkit_spatial::Pose)"
            ));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
