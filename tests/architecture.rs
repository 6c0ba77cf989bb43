//! ARCHITECTURE.md is kept true: its layer table names every top-level module of the
//! workspace's three crates (`crates/core/src/`, `crates/fmu/src/`, `src/`) and the crate it
//! is in, no module uses (`crate::name`) one its row does not list, no row lists a module of
//! a crate above its own, the only circles among the listed uses are the ones it names, the
//! crates depend on each other only downwards and the core and the FMU on none of the
//! command line's or the plots' crates, and every path it mentions exists.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The circles ARCHITECTURE.md names as known (each strongly connected set of modules,
/// sorted).
const KNOWN_CIRCLES: &[&[&str]] = &[];

fn architecture() -> String {
    fs::read_to_string(Path::new(ROOT).join("ARCHITECTURE.md")).expect("ARCHITECTURE.md")
}

/// The workspace's crates, lowest first, with their source folders: a crate may depend on
/// those before it.
const CRATES: [(&str, &str); 3] = [
    ("drillsim-core", "crates/core"),
    ("drillsim-fmu", "crates/fmu"),
    ("drillsim-cli", "."),
];

/// The layer table's crates: module -> its crate.
fn declared_crates() -> BTreeMap<String, String> {
    let mut table = BTreeMap::new();
    for line in architecture().lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells.len() == 6 && cells[1].starts_with('`') {
            let name = cells[1].trim_matches('`').to_string();
            table.insert(name, cells[2].trim_matches('`').to_string());
        }
    }
    table
}

/// The layer table: module -> the modules it may use.
fn declared() -> BTreeMap<String, BTreeSet<String>> {
    let mut table = BTreeMap::new();
    for line in architecture().lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        // `| `name` | crate | what | may use |` -> ["", "`name`", crate, what, uses, ""]
        if cells.len() != 6 || !cells[1].starts_with('`') {
            continue;
        }
        let name = cells[1].trim_matches('`').to_string();
        let uses = cells[4]
            .split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(str::to_string)
            .collect();
        table.insert(name, uses);
    }
    table
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).expect("a source folder") {
        let path = entry.expect("an entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level modules of each crate's `src/` (files and folders but `lib.rs` and
/// `main.rs`): module -> its crate.
fn crate_modules() -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for (name, dir) in CRATES {
        let src = Path::new(ROOT).join(dir).join("src");
        for p in fs::read_dir(&src)
            .expect("src")
            .map(|e| e.expect("an entry").path())
        {
            let Some(module) = p.file_stem().and_then(|s| s.to_str()) else {
                continue;
            };
            if (p.is_dir() || p.extension().is_some_and(|e| e == "rs"))
                && module != "lib"
                && module != "main"
            {
                // A module may be a file and a folder (`driver.rs`, `driver/`), in one crate.
                let previous = out.insert(module.to_string(), name.to_string());
                assert!(
                    previous.is_none_or(|p| p == name),
                    "two crates have a module {module}"
                );
            }
        }
    }
    out
}

/// The top-level modules of the workspace.
fn modules() -> BTreeSet<String> {
    crate_modules().into_keys().collect()
}

/// Source text without `//` comments (doc comments name modules they do not use).
fn code_of(text: &str) -> String {
    text.lines()
        .map(|l| l.find("//").map_or(l, |i| &l[..i]))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The modules a source text names through `crate::`, plain or in a `crate::{...}` group.
fn uses_in(code: &str, modules: &BTreeSet<String>) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for word in group[..end].split(|c: char| !(c.is_alphanumeric() || c == '_')) {
                if modules.contains(word) {
                    found.insert(word.to_string());
                }
            }
        } else {
            let word: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if modules.contains(&word) {
                found.insert(word);
            }
        }
    }
    found
}

/// What each top-level module uses, from its files.
fn actual() -> BTreeMap<String, BTreeSet<String>> {
    let modules = modules();
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (_, dir) in CRATES {
        let src = Path::new(ROOT).join(dir).join("src");
        let mut files = Vec::new();
        rust_files(&src, &mut files);
        for file in files {
            let rel = file.strip_prefix(&src).expect("under src");
            let first = rel.components().next().expect("a component");
            let top = Path::new(first.as_os_str())
                .file_stem()
                .and_then(|s| s.to_str())
                .expect("a name")
                .to_string();
            if !modules.contains(&top) {
                continue;
            }
            let code = code_of(&fs::read_to_string(&file).expect("a source file"));
            let mut uses = uses_in(&code, &modules);
            uses.remove(&top);
            graph.entry(top).or_default().extend(uses);
        }
    }
    graph
}

#[test]
fn the_layer_table_names_every_module_and_every_use() {
    let declared = declared();
    let modules = modules();
    let named: BTreeSet<String> = declared.keys().cloned().collect();
    assert_eq!(
        named, modules,
        "ARCHITECTURE.md's table against the modules of the crates"
    );
    assert_eq!(
        declared_crates(),
        crate_modules(),
        "ARCHITECTURE.md's crate of each module against where it is"
    );
    // A row lists only modules of its own crate or of a crate below it.
    let rank = |c: &str| CRATES.iter().position(|(n, _)| *n == c).expect("a crate");
    let crates = crate_modules();
    for (module, uses) in &declared {
        for u in uses.iter().filter(|u| crates.contains_key(*u)) {
            assert!(
                rank(&crates[u]) <= rank(&crates[module]),
                "{module} ({}) lists {u} of {}, a crate above it",
                crates[module],
                crates[u]
            );
        }
    }
    for (module, uses) in actual() {
        let allowed = &declared[&module];
        let extra: Vec<_> = uses.difference(allowed).collect();
        assert!(
            extra.is_empty(),
            "{module} uses {extra:?}, which ARCHITECTURE.md does not list for it"
        );
    }
    // Every listed use is a module (no typo hides a rule).
    for (module, uses) in &declared {
        for u in uses {
            assert!(modules.contains(u), "{module} lists an unknown module {u}");
        }
    }
}

/// The strongly connected components of more than one module (Tarjan's algorithm).
fn circles(graph: &BTreeMap<String, BTreeSet<String>>) -> BTreeSet<Vec<String>> {
    struct Search<'a> {
        graph: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on_stack: BTreeSet<&'a str>,
        found: BTreeSet<Vec<String>>,
    }
    impl<'a> Search<'a> {
        fn visit(&mut self, v: &'a str) {
            let i = self.index.len();
            self.index.insert(v, i);
            self.low.insert(v, i);
            self.stack.push(v);
            self.on_stack.insert(v);
            for w in self.graph.get(v).into_iter().flatten() {
                let w = w.as_str();
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let lw = self.low[w];
                    let lv = self.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(lw);
                } else if self.on_stack.contains(w) {
                    let iw = self.index[w];
                    let lv = self.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(iw);
                }
            }
            if self.low[v] == self.index[v] {
                let mut component = Vec::new();
                loop {
                    let w = self.stack.pop().expect("on the stack");
                    self.on_stack.remove(w);
                    component.push(w.to_string());
                    if w == v {
                        break;
                    }
                }
                if component.len() > 1 {
                    component.sort();
                    self.found.insert(component);
                }
            }
        }
    }
    let mut search = Search {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        found: BTreeSet::new(),
    };
    for v in graph.keys() {
        if !search.index.contains_key(v.as_str()) {
            search.visit(v);
        }
    }
    search.found
}

#[test]
fn the_only_circles_are_the_named_ones() {
    let known: BTreeSet<Vec<String>> = KNOWN_CIRCLES
        .iter()
        .map(|c| c.iter().map(|s| s.to_string()).collect())
        .collect();
    assert_eq!(circles(&declared()), known, "circles of the layer table");
    // The circle finder itself, on a graph with one circle and a tail.
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (a, b) in [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")] {
        g.entry(a.into()).or_default().insert(b.into());
    }
    let expected: BTreeSet<Vec<String>> = [vec!["a".into(), "b".into(), "c".into()]].into();
    assert_eq!(circles(&g), expected);
}

#[test]
fn every_path_it_names_exists() {
    let text = architecture();
    let mut checked = 0;
    for word in text.split(|c: char| c == '`' || c.is_whitespace() || c == '(' || c == ')') {
        let path = word.trim_end_matches([',', '.', ';', ':']);
        if ["src/", "tests/", "scripts/", "crates/"]
            .iter()
            .any(|p| path.starts_with(p))
        {
            assert!(
                Path::new(ROOT).join(path).exists(),
                "ARCHITECTURE.md names {path}, which does not exist"
            );
            checked += 1;
        }
    }
    assert!(checked > 10, "only {checked} paths found");
}

/// The `[dependencies]` of a manifest: their names as the code sees them.
fn dependencies(manifest: &str) -> BTreeSet<String> {
    let text = fs::read_to_string(Path::new(ROOT).join(manifest)).expect("a manifest");
    let mut names = BTreeSet::new();
    let mut inside = false;
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            inside = line == "[dependencies]";
        } else if inside && !line.is_empty() && !line.starts_with('#') {
            names.insert(line.split('=').next().expect("a key").trim().to_string());
        }
    }
    names
}

#[test]
fn the_crates_depend_downwards_and_the_core_on_no_face() {
    let core = dependencies("crates/core/Cargo.toml");
    let fmu = dependencies("crates/fmu/Cargo.toml");
    let cli = dependencies("Cargo.toml");
    // Downwards only: the core on no crate of the workspace, the FMU on the core alone.
    assert!(!core.iter().any(|d| d.starts_with("drillsim")), "{core:?}");
    assert_eq!(
        fmu,
        ["drillsim-core".to_string()].into(),
        "the FMU's dependencies"
    );
    assert!(
        cli.contains("drillsim-core") && cli.contains("drillsim"),
        "{cli:?}"
    );
    // No command-line, terminal, parallel-run, plotting or file-format crate below the
    // command line: the FMU's binary carries the model, nothing else.
    for face in [
        "clap",
        "indicatif",
        "rayon",
        "plotters",
        "signal-hook",
        "zmij",
        "cpu-time",
    ] {
        assert!(!core.contains(face), "the core depends on {face}");
    }
    assert!(!core.iter().any(|d| d.starts_with("arrow")), "{core:?}");
    // The only unsafe code is the FMU crate's: the other two forbid it.
    for lib in ["crates/core/src/lib.rs", "src/lib.rs"] {
        let text = fs::read_to_string(Path::new(ROOT).join(lib)).expect("a lib.rs");
        assert!(
            text.contains("#![forbid(unsafe_code)]"),
            "{lib} does not forbid unsafe code"
        );
    }
}
