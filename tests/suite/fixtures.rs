//! Every error message, each shown by a fixture file under tests/fixtures/errors/ with its
//! expected rendering beside it (`NAME.stderr`). An optional `NAME.args` adds arguments.

use super::{root, spinet};

#[test]
fn every_error_fixture_renders_as_expected() {
    let dir = root().join("tests/fixtures/errors");
    let bless = std::env::var_os("SPINET_BLESS").is_some();
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            (p.extension()? == "yaml")
                .then(|| p.file_stem().unwrap().to_string_lossy().into_owned())
        })
        .collect();
    names.sort();
    assert!(names.len() >= 60, "fixtures missing: {}", names.len());
    let mut failures = Vec::new();
    for name in &names {
        let rel = format!("tests/fixtures/errors/{name}.yaml");
        let mut args = vec!["check".to_string(), rel];
        if let Ok(extra) = std::fs::read_to_string(dir.join(format!("{name}.args"))) {
            args.extend(extra.split_whitespace().map(str::to_string));
        }
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = spinet(&argv);
        let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
        assert_eq!(out.status.code(), Some(1), "{name}: exit code\n{stderr}");
        assert!(out.stdout.is_empty(), "{name}: printed to stdout");
        assert!(stderr.starts_with("error: "), "{name}: {stderr}");
        let expected_path = dir.join(format!("{name}.stderr"));
        if bless {
            std::fs::write(&expected_path, &stderr).unwrap();
            continue;
        }
        let expected = std::fs::read_to_string(&expected_path)
            .unwrap_or_else(|_| panic!("{name}: no {name}.stderr (run with SPINET_BLESS=1)"));
        if expected != stderr {
            failures.push(format!("--- {name}: expected\n{expected}--- got\n{stderr}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_fixture_error_is_located() {
    // Each error's next line is its place: a fixture's line, or for an override given on the
    // command line (an `.args` fixture) its item, `command line (--set PATH)`.
    for e in std::fs::read_dir(root().join("tests/fixtures/errors")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|x| x != "stderr") {
            continue;
        }
        let text = std::fs::read_to_string(&p).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            if line.starts_with("error: ") {
                let next = lines.get(i + 1).copied().unwrap_or("");
                let located = next.starts_with("  --> tests/fixtures/")
                    || (p.with_extension("args").exists()
                        && next.starts_with("  --> command line (--"));
                assert!(located, "{}: `{line}` has no location\n{text}", p.display());
            }
        }
    }
}
