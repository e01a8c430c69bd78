//! `roche sweep` as a user runs it: a 2 × 2 sweep of Sod's shock tube (resolution × Riemann
//! solver) leaves one run directory per variant and a `sweep.json` whose figures converge
//! with resolution, and a bad value is refused before anything is written.

mod common;
use common::{roche, stderr, stdout, workspace_root};

/// Just enough JSON to read `sweep.json` back (the crate has no JSON dependency of its own).
#[derive(Debug, Clone, PartialEq)]
enum Json {
    Null,
    Bool(bool),
    Num(f64),
    Str(String),
    Arr(Vec<Json>),
    Obj(Vec<(String, Json)>),
}

impl Json {
    fn get(&self, key: &str) -> &Json {
        match self {
            Json::Obj(items) => items
                .iter()
                .find(|(k, _)| k == key)
                .map(|(_, v)| v)
                .unwrap_or_else(|| panic!("no key {key:?} in {self:?}")),
            _ => panic!("{self:?} is not an object (looking for {key:?})"),
        }
    }

    fn num(&self) -> f64 {
        match self {
            Json::Num(v) => *v,
            _ => panic!("{self:?} is not a number"),
        }
    }

    fn str(&self) -> &str {
        match self {
            Json::Str(s) => s,
            _ => panic!("{self:?} is not a string"),
        }
    }

    fn arr(&self) -> &[Json] {
        match self {
            Json::Arr(items) => items,
            _ => panic!("{self:?} is not an array"),
        }
    }
}

struct Parser<'a> {
    text: &'a [u8],
    at: usize,
}

impl Parser<'_> {
    fn parse(text: &str) -> Result<Json, String> {
        let mut p = Parser {
            text: text.as_bytes(),
            at: 0,
        };
        let value = p.value()?;
        p.space();
        if p.at != p.text.len() {
            return Err(format!("trailing text at byte {}", p.at));
        }
        Ok(value)
    }

    fn space(&mut self) {
        while self.at < self.text.len() && self.text[self.at].is_ascii_whitespace() {
            self.at += 1;
        }
    }

    fn eat(&mut self, byte: u8) -> Result<(), String> {
        self.space();
        if self.text.get(self.at) == Some(&byte) {
            self.at += 1;
            Ok(())
        } else {
            Err(format!("expected {:?} at byte {}", byte as char, self.at))
        }
    }

    fn value(&mut self) -> Result<Json, String> {
        self.space();
        let rest = &self.text[self.at..];
        for (word, value) in [
            (&b"null"[..], Json::Null),
            (b"true", Json::Bool(true)),
            (b"false", Json::Bool(false)),
        ] {
            if rest.starts_with(word) {
                self.at += word.len();
                return Ok(value);
            }
        }
        match rest.first() {
            Some(b'"') => self.string().map(Json::Str),
            Some(b'[') => {
                self.at += 1;
                let mut items = Vec::new();
                self.space();
                if self.text.get(self.at) == Some(&b']') {
                    self.at += 1;
                    return Ok(Json::Arr(items));
                }
                loop {
                    items.push(self.value()?);
                    self.space();
                    match self.text.get(self.at) {
                        Some(b',') => self.at += 1,
                        Some(b']') => {
                            self.at += 1;
                            return Ok(Json::Arr(items));
                        }
                        _ => return Err(format!("bad array at byte {}", self.at)),
                    }
                }
            }
            Some(b'{') => {
                self.at += 1;
                let mut items = Vec::new();
                self.space();
                if self.text.get(self.at) == Some(&b'}') {
                    self.at += 1;
                    return Ok(Json::Obj(items));
                }
                loop {
                    self.space();
                    let key = self.string()?;
                    self.eat(b':')?;
                    items.push((key, self.value()?));
                    self.space();
                    match self.text.get(self.at) {
                        Some(b',') => self.at += 1,
                        Some(b'}') => {
                            self.at += 1;
                            return Ok(Json::Obj(items));
                        }
                        _ => return Err(format!("bad object at byte {}", self.at)),
                    }
                }
            }
            _ => {
                let start = self.at;
                while self.at < self.text.len()
                    && matches!(
                        self.text[self.at],
                        b'-' | b'+' | b'.' | b'e' | b'E' | b'0'..=b'9'
                    )
                {
                    self.at += 1;
                }
                let word = std::str::from_utf8(&self.text[start..self.at]).unwrap();
                word.parse::<f64>()
                    .map(Json::Num)
                    .map_err(|_| format!("bad value {word:?} at byte {start}"))
            }
        }
    }

    fn string(&mut self) -> Result<String, String> {
        self.eat(b'"')?;
        let mut out = String::new();
        let mut chars = std::str::from_utf8(&self.text[self.at..])
            .map_err(|e| e.to_string())?
            .char_indices();
        while let Some((i, c)) = chars.next() {
            match c {
                '"' => {
                    self.at += i + 1;
                    return Ok(out);
                }
                '\\' => match chars.next().map(|p| p.1) {
                    Some('n') => out.push('\n'),
                    Some('t') => out.push('\t'),
                    Some('u') => {
                        let hex: String =
                            (0..4).filter_map(|_| chars.next().map(|p| p.1)).collect();
                        let code = u32::from_str_radix(&hex, 16).map_err(|e| e.to_string())?;
                        out.push(char::from_u32(code).unwrap_or('\u{fffd}'));
                    }
                    Some(other) => out.push(other),
                    None => break,
                },
                c => out.push(c),
            }
        }
        Err("unterminated string".into())
    }
}

/// Sod's tube at 50 and 100 cells with Osher's and the HLLC flux: four variants, in order,
/// each with its own run directory and an `l1_error`, and for both solvers the density error
/// falls with resolution (a shock-capturing scheme converges at first order near the shock).
#[test]
fn sod_sweep_runs_every_variant_in_order_and_converges() {
    let dir = tempfile::tempdir().unwrap();
    let scene = workspace_root().join("scenarios/sod.toml");
    let out = roche(
        dir.path(),
        &[
            "sweep",
            scene.to_str().unwrap(),
            "--vary",
            "grid.mesh.n_x=50,100",
            "--vary",
            "grid.riemann=osher,hllc",
            "--set",
            "output.plots=false",
            "--out",
            "sw",
            "--jobs",
            "2",
            "--threads",
            "2",
        ],
    );
    assert!(out.status.success(), "{}\n{}", stdout(&out), stderr(&out));
    let sweep = dir.path().join("sw");
    let expected = [
        ("0-grid.mesh.n_x=50,grid.riemann=osher", 50.0, "osher"),
        ("1-grid.mesh.n_x=50,grid.riemann=hllc", 50.0, "hllc"),
        ("2-grid.mesh.n_x=100,grid.riemann=osher", 100.0, "osher"),
        ("3-grid.mesh.n_x=100,grid.riemann=hllc", 100.0, "hllc"),
    ];
    for (name, ..) in &expected {
        assert!(
            sweep.join(name).join("summary.json").is_file(),
            "{name}/summary.json missing"
        );
    }
    let text = std::fs::read_to_string(sweep.join("sweep.json")).unwrap();
    let json = Parser::parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(json.get("scene").str(), "sod");
    let vary = json.get("vary").arr();
    assert_eq!(vary.len(), 2);
    assert_eq!(vary[0].get("key").str(), "grid.mesh.n_x");
    assert_eq!(vary[1].get("values").arr().len(), 2);
    assert!(json.get("wall_seconds").num() > 0.0);

    let variants = json.get("variants").arr();
    assert_eq!(variants.len(), 4);
    let mut l1 = Vec::new();
    for (k, (v, (name, n_x, riemann))) in variants.iter().zip(&expected).enumerate() {
        assert_eq!(v.get("index").num(), k as f64);
        assert_eq!(v.get("status").str(), "ok");
        assert_eq!(v.get("dir").str(), *name);
        let overrides = v.get("overrides");
        assert_eq!(overrides.get("grid.mesh.n_x").num(), *n_x);
        assert_eq!(overrides.get("grid.riemann").str(), *riemann);
        assert!(v.get("wall_seconds").num() > 0.0);
        let figures = v.get("figures");
        assert_eq!(figures.get("threads").num(), 1.0, "2 threads over 2 jobs");
        let e = figures.get("l1_error").num();
        assert!(e.is_finite() && e > 0.0, "variant {k}: l1_error = {e}");
        l1.push(e);
    }
    // Variants 0, 1 are n_x = 50 (osher, hllc); 2, 3 are n_x = 100.
    for (solver, coarse, fine) in [("osher", l1[0], l1[2]), ("hllc", l1[1], l1[3])] {
        assert!(
            fine < coarse,
            "{solver}: L1 error at 100 cells {fine} is not below that at 50 cells {coarse}"
        );
    }
    // No Spruit figures in a shock tube: no fits, no Spruit plots.
    assert_eq!(json.get("fits"), &Json::Obj(Vec::new()));
    assert!(!sweep.join("alpha_vs_mach.png").exists());
    let table = stdout(&out);
    assert!(table.contains("total wall time"), "{table}");
    assert_eq!(
        table.lines().filter(|l| l.contains("  ok  ")).count(),
        4,
        "{table}"
    );
}

/// A single numeric `--vary` draws the wall-time plot.
#[test]
fn single_numeric_vary_draws_the_wall_time_plot() {
    let dir = tempfile::tempdir().unwrap();
    let scene = workspace_root().join("scenarios/sod.toml");
    let out = roche(
        dir.path(),
        &[
            "sweep",
            scene.to_str().unwrap(),
            "--vary",
            "grid.mesh.n_x=40,80",
            "--set",
            "output.plots=true",
            "--out",
            "sw",
        ],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let png = std::fs::read(dir.path().join("sw/sweep.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
    assert!(dir.path().join("sw/0-grid.mesh.n_x=40").is_dir());
    assert!(dir.path().join("sw/1-grid.mesh.n_x=80").is_dir());
}

/// An out-of-range value in any variant is the scene's own error, exit 2, nothing written.
#[test]
fn bad_value_is_refused_before_anything_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let scene = workspace_root().join("scenarios/sod.toml");
    let out = roche(
        dir.path(),
        &[
            "sweep",
            scene.to_str().unwrap(),
            "--vary",
            "grid.courant=0.3,7",
            "--out",
            "sw",
        ],
    );
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("grid.courant"), "{}", stderr(&out));
    assert!(
        !dir.path().join("sw").exists(),
        "the sweep directory was created"
    );
    assert!(!dir.path().join("runs").exists());
}
