//! ARCHITECTURE.md is kept true: its layer table names every top-level module of `src/`, no
//! module uses (`crate::name`) one its row does not list, the only circles among the listed
//! uses are the ones it names, and every `src/...` path it mentions exists.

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

/// The layer table: module -> the modules it may use.
fn declared() -> BTreeMap<String, BTreeSet<String>> {
    let mut table = BTreeMap::new();
    for line in architecture().lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        // `| `name` | what | may use |` -> ["", "`name`", what, uses, ""]
        if cells.len() != 5 || !cells[1].starts_with('`') {
            continue;
        }
        let name = cells[1].trim_matches('`').to_string();
        let uses = cells[3]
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

/// The top-level modules of `src/` (files and folders but `lib.rs` and `main.rs`).
fn modules() -> BTreeSet<String> {
    let src = Path::new(ROOT).join("src");
    fs::read_dir(&src)
        .expect("src")
        .map(|e| e.expect("an entry").path())
        .filter_map(|p| {
            let name = p.file_stem()?.to_str()?.to_string();
            (p.is_dir() || p.extension().is_some_and(|e| e == "rs"))
                .then_some(name)
                .filter(|n| n != "lib" && n != "main")
        })
        .collect()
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
    let src = Path::new(ROOT).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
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
    graph
}

#[test]
fn the_layer_table_names_every_module_and_every_use() {
    let declared = declared();
    let modules = modules();
    let named: BTreeSet<String> = declared.keys().cloned().collect();
    assert_eq!(
        named, modules,
        "ARCHITECTURE.md's table against the modules of src/"
    );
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
        if path.starts_with("src/") || path.starts_with("tests/") || path.starts_with("scripts/") {
            assert!(
                Path::new(ROOT).join(path).exists(),
                "ARCHITECTURE.md names {path}, which does not exist"
            );
            checked += 1;
        }
    }
    assert!(checked > 10, "only {checked} paths found");
}
