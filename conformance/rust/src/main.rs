//! `mr_conformance`: runs every fixture (format 1, `docs/SPEC.md` §4) through the Rust crate
//! `modern_robotics` and reports every failing element.
//!
//! ```text
//! mr_conformance [FIXTURE_DIR_OR_FILE] [--json OUT.json] [--quiet]
//! ```
//!
//! The directory defaults to `fixtures`; every `*.json` file directly inside it is read
//! (subdirectories such as `robots/` and other files are skipped). The exit status is 0 only
//! if at least one case ran and every case passed; see `conformance/RUNNERS.md`.

mod analytic;
mod check;
mod dispatch;
mod ik;
mod urdf;
mod value;

use check::{num_json, CaseCheck, Failure, Stats, Tol, CATEGORIES, FLAGS};
use serde_json::{json, Map, Value};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use value::{CallErr, Inputs};

thread_local! {
    static PANIC_MESSAGE: RefCell<Option<String>> = const { RefCell::new(None) };
}

struct Options {
    fixtures: PathBuf,
    json: Option<PathBuf>,
    quiet: bool,
}

fn usage() -> ! {
    eprintln!("usage: mr_conformance [FIXTURE_DIR_OR_FILE] [--json OUT.json] [--quiet]");
    std::process::exit(2);
}

fn parse_args() -> Options {
    let mut opts = Options {
        fixtures: PathBuf::from("fixtures"),
        json: None,
        quiet: false,
    };
    let mut positional = 0;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--json" => opts.json = Some(args.next().unwrap_or_else(|| usage()).into()),
            "--quiet" | "-q" => opts.quiet = true,
            "-h" | "--help" => usage(),
            s if s.starts_with('-') => usage(),
            s => {
                positional += 1;
                if positional > 1 {
                    usage();
                }
                opts.fixtures = PathBuf::from(s);
            }
        }
    }
    opts
}

/// Everything the run found.
#[derive(Default)]
struct Run {
    files: usize,
    stats: BTreeMap<String, Stats>,
    failures: Vec<Value>,
    errors: Vec<Value>,
}

impl Run {
    fn error(&mut self, file: &str, message: String) {
        eprintln!("ERROR {file}: {message}");
        self.errors.push(json!({"file": file, "message": message}));
    }

    /// The document's `cases`; a missing or non-list one is an error of `file` (`None`).
    fn cases<'a>(&mut self, file: &str, doc: &'a Value) -> Option<&'a Vec<Value>> {
        let cases = doc.get("cases").and_then(Value::as_array);
        if cases.is_none() {
            self.error(file, "\"cases\" missing or not a list".into());
        }
        cases
    }

    /// Counts one case's check in `function`'s statistics; true when the case passed.
    fn tally(&mut self, function: &str, check: &CaseCheck) -> bool {
        let stats = self.stats.entry(function.to_owned()).or_default();
        stats.cases += 1;
        stats.max_abs_err = stats.max_abs_err.max(check.max_abs);
        stats.max_rel_err = stats.max_rel_err.max(check.max_rel);
        if check.passed() {
            stats.passed += 1;
        } else {
            stats.failed += 1;
        }
        check.passed()
    }

    /// One failure of case `id` (with its `comment`) in the report.
    fn push_failure(
        &mut self,
        file: &str,
        function: &str,
        (id, comment): (&Value, &str),
        f: &Failure,
        tol: Tol,
    ) {
        self.failures.push(json!({
            "file": file, "function": function, "id": id, "comment": comment,
            "kind": f.kind, "output": f.output, "index": f.index,
            "actual": f.actual, "expected": f.expected,
            "tolerance": {"abs": num_json(tol.abs), "rel": num_json(tol.rel)},
            "message": f.message,
        }));
    }

    /// Records a case of the robust-IK, subproblem and all-solutions documents (checked
    /// against `tol`): its statistics, and each failure as a `FAIL` line and a report entry.
    fn record(&mut self, file: &str, function: &str, case: &Value, check: &CaseCheck, tol: Tol) {
        if self.tally(function, check) {
            return;
        }
        let (id, comment) = case_label(case);
        for f in &check.failures {
            println!(
                "FAIL {file} {function} case {id} ({comment:?}) {}: {}",
                f.kind, f.message
            );
            self.push_failure(file, function, (&id, &comment), f, tol);
        }
    }
}

/// A case's `id` (null when absent) and `comment` (empty when absent), as the report
/// names it.
fn case_label(case: &Value) -> (Value, String) {
    let id = case.get("id").cloned().unwrap_or(Value::Null);
    let comment = case
        .get("comment")
        .and_then(Value::as_str)
        .unwrap_or("")
        .to_owned();
    (id, comment)
}

fn fixture_files(path: &Path) -> Result<Vec<PathBuf>, String> {
    if path.is_file() {
        return Ok(vec![path.to_path_buf()]);
    }
    let rd = std::fs::read_dir(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut files: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    Ok(files)
}

fn run_file(run: &mut Run, path: &Path) {
    let file = path.display().to_string();
    run.files += 1;
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) => return run.error(&file, format!("cannot read: {e}")),
    };
    let doc: Value = match serde_json::from_str(&text) {
        Ok(d) => d,
        Err(e) => return run.error(&file, format!("not valid JSON: {e}")),
    };
    if doc.get("format").and_then(Value::as_i64) != Some(1) {
        return run.error(
            &file,
            "not a format-1 fixture (\"format\": 1 missing)".into(),
        );
    }
    let function = match doc.get("function").and_then(Value::as_str) {
        Some(f) => f.to_owned(),
        None => return run.error(&file, "\"function\" missing".into()),
    };
    if function == ik::FUNCTION || function == "Subproblems" || function == analytic::IK_FUNCTION {
        return ik::run_doc(run, &file, &doc);
    }
    if !dispatch::FUNCTIONS.contains(&function.as_str())
        && !urdf::FUNCTIONS.contains(&function.as_str())
    {
        return run.error(&file, format!("unknown function '{function}'"));
    }
    let base = Tol {
        abs: 1e-6,
        rel: 1e-6,
    };
    let file_tol = match doc.get("tolerance") {
        None => base,
        Some(t) => match Tol::parse(t, base) {
            Ok(t) => t,
            Err(e) => return run.error(&file, e),
        },
    };
    let Some(cases) = run.cases(&file, &doc) else {
        return;
    };
    for case in cases {
        run_case(run, &file, &function, case, file_tol);
    }
}

fn run_case(run: &mut Run, file: &str, function: &str, case: &Value, file_tol: Tol) {
    let empty = Map::new();
    let obj = case.as_object().unwrap_or(&empty);
    let (id, comment) = case_label(case);
    let mut check = CaseCheck::default();
    let mut tol = file_tol;

    let flags_ok = match obj.get("flags") {
        None => true,
        Some(Value::Array(fl)) => {
            let mut ok = true;
            for f in fl {
                match f.as_str() {
                    Some(s) if FLAGS.contains(&s) => {}
                    _ => {
                        ok = false;
                        check.fail("flag", None, format!("unknown flag {f}"));
                    }
                }
            }
            ok
        }
        Some(_) => {
            check.fail("fixture", None, "\"flags\" is not a list".into());
            false
        }
    };
    if let Some(t) = obj.get("tolerance") {
        match Tol::parse(t, file_tol) {
            Ok(t) => tol = t,
            Err(e) => check.fail("fixture", None, e),
        }
    }
    let input = obj.get("input").and_then(Value::as_object);
    let expected = obj.get("expected");
    let expected_error = obj.get("expected_error");
    match (input, expected, expected_error) {
        _ if !flags_ok => {}
        (None, _, _) => check.fail("fixture", None, "\"input\" missing or not an object".into()),
        (_, Some(_), Some(_)) => check.fail(
            "fixture",
            None,
            "both \"expected\" and \"expected_error\"".into(),
        ),
        (_, None, None) => check.fail(
            "fixture",
            None,
            "neither \"expected\" nor \"expected_error\"".into(),
        ),
        (Some(input), expected, expected_error) => {
            let inputs = Inputs::new(input);
            PANIC_MESSAGE.with(|m| m.borrow_mut().take());
            let outcome = catch_unwind(AssertUnwindSafe(|| dispatch::call(function, &inputs)));
            let outcome = match outcome {
                Ok(Some(o)) => Some(o),
                Ok(None) => {
                    check.fail(
                        "fixture",
                        None,
                        format!("{function} is not dispatched by this runner"),
                    );
                    None
                }
                Err(_) => {
                    let msg = PANIC_MESSAGE
                        .with(|m| m.borrow_mut().take())
                        .unwrap_or_default();
                    check.fail("panic", None, format!("the call panicked: {msg}"));
                    None
                }
            };
            match (outcome, expected, expected_error) {
                (None, _, _) => {}
                (Some(Err(CallErr::Fixture(m))), _, _) => check.fail("fixture", None, m),
                (Some(Ok(_)), None, Some(cat)) => check.fail(
                    "error",
                    None,
                    format!("expected error {cat} but the call succeeded"),
                ),
                (Some(Err(CallErr::Category { category, message })), None, Some(cat)) => {
                    match cat.as_str() {
                        Some(c) if CATEGORIES.contains(&c) => {
                            if c != category {
                                check.fail(
                                    "error",
                                    None,
                                    format!("expected error {c}, got {category}: {message}"),
                                )
                            }
                        }
                        _ => check.fail("fixture", None, format!("unknown error category {cat}")),
                    }
                }
                (Some(Err(CallErr::Category { category, message })), Some(_), None) => check.fail(
                    "error",
                    None,
                    format!("unexpected error {category}: {message}"),
                ),
                (Some(Ok(outs)), Some(exp), None) => match exp.as_object() {
                    Some(exp) if !exp.is_empty() => {
                        for (key, ev) in exp {
                            match outs.iter().find(|(k, _)| k == key) {
                                Some((_, a)) => check.compare(key, a, ev, tol),
                                None => check.fail(
                                    "fixture",
                                    Some(key),
                                    format!(
                                        "{function} has no output '{key}' (outputs: {})",
                                        outs.iter().map(|(k, _)| *k).collect::<Vec<_>>().join(", ")
                                    ),
                                ),
                            }
                        }
                    }
                    _ => check.fail(
                        "fixture",
                        None,
                        "\"expected\" is not a non-empty object".into(),
                    ),
                },
                (Some(_), _, _) => {
                    unreachable!("expected/expected_error combinations checked above")
                }
            }
        }
    }

    if run.tally(function, &check) {
        return;
    }
    for f in &check.failures {
        let index = f
            .index
            .iter()
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(", ");
        let what = match &f.output {
            Some(o) if f.index.is_empty() => format!(" {o}"),
            Some(o) => format!(" {o}[{index}]"),
            None => String::new(),
        };
        let values = if f.kind == "value" {
            format!(" actual {} expected {}", f.actual, f.expected)
        } else {
            String::new()
        };
        println!(
            "FAIL {file} {function} case {id} ({comment:?}){what}:{values} tol(abs {:e}, rel {:e}) {}: {}",
            tol.abs, tol.rel, f.kind, f.message
        );
        run.push_failure(file, function, (&id, &comment), f, tol);
    }
    if check.suppressed > 0 {
        println!(
            "FAIL {file} {function} case {id} ({comment:?}): … and {} more failing elements",
            check.suppressed
        );
    }
}

fn main() {
    let opts = parse_args();
    std::panic::set_hook(Box::new(|info| {
        let msg = match (
            info.payload().downcast_ref::<&str>(),
            info.payload().downcast_ref::<String>(),
        ) {
            (Some(s), _) => s.to_string(),
            (_, Some(s)) => s.clone(),
            _ => "(no message)".into(),
        };
        let loc = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        PANIC_MESSAGE.with(|m| *m.borrow_mut() = Some(format!("{msg}{loc}")));
    }));

    let mut run = Run::default();
    let fixtures = opts.fixtures.display().to_string();
    match fixture_files(&opts.fixtures) {
        Ok(files) if files.is_empty() => run.error(&fixtures, "no *.json fixture files".into()),
        Ok(files) => {
            files.iter().for_each(|f| run_file(&mut run, f));
            // Beyond the reference: robots imported from URDF (fixtures/urdf/), then the
            // IK property cases (fixtures/ik/), each run when its directory exists.
            let urdf_dir = opts.fixtures.join("urdf");
            if urdf_dir.is_dir() {
                match fixture_files(&urdf_dir) {
                    Ok(files) => files.iter().for_each(|f| run_file(&mut run, f)),
                    Err(e) => run.error(&urdf_dir.display().to_string(), e),
                }
            }
            ik::run_dir(&mut run, &opts.fixtures);
        }
        Err(e) => run.error(&fixtures, e),
    }

    let cases: usize = run.stats.values().map(|s| s.cases).sum();
    let passed: usize = run.stats.values().map(|s| s.passed).sum();
    let failed = cases - passed;
    if cases == 0 && run.errors.is_empty() {
        run.error(&fixtures, "no cases".into());
    }
    if !opts.quiet {
        for (name, s) in &run.stats {
            println!(
                "{name:<28} {:>5} cases {:>5} passed {:>5} failed  max abs {:.2e}  max rel {:.2e}",
                s.cases, s.passed, s.failed, s.max_abs_err, s.max_rel_err
            );
        }
    }
    println!(
        "rust: {} files, {cases} cases, {passed} passed, {failed} failed, {} errors",
        run.files,
        run.errors.len()
    );

    if let Some(path) = &opts.json {
        let functions: Map<String, Value> = run
            .stats
            .iter()
            .map(|(k, s)| (k.clone(), s.to_json()))
            .collect();
        let doc = json!({
            "backend": "rust",
            "fixtures": fixtures,
            "summary": {"files": run.files, "cases": cases, "passed": passed, "failed": failed,
                        "errors": run.errors.len()},
            "functions": functions,
            "failures": run.failures,
            "errors": run.errors,
        });
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            let _ = std::fs::create_dir_all(dir);
        }
        let text = serde_json::to_string_pretty(&doc).expect("JSON serialisation cannot fail");
        if let Err(e) = std::fs::write(path, text + "\n") {
            eprintln!("ERROR cannot write {}: {e}", path.display());
            std::process::exit(2);
        }
    }
    std::process::exit(if failed == 0 && run.errors.is_empty() {
        0
    } else {
        1
    });
}
