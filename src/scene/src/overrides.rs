//! `--set key=value` overrides applied to a scene document before it is typed.

use crate::error::{SceneError, SceneProblem};

/// Applies each `dotted.key=value` to `doc`. The value is read as a TOML value
/// (`0.01`, `true`, `"monaghan"`, `[1, 2]`); anything that is not valid TOML is taken as a
/// bare string, so `--set viscosity.kind=monaghan` works without quotes.
///
/// Returns the dotted keys that were set, so later errors can say they came from the
/// command line.
pub(crate) fn apply(
    doc: &mut toml::Table,
    overrides: &[String],
    file: &str,
) -> Result<Vec<String>, SceneError> {
    let mut keys = Vec::with_capacity(overrides.len());
    for item in overrides {
        let Some((key, raw)) = item.split_once('=') else {
            return Err(command_line_error(
                file,
                item,
                "",
                "an override is written key=value, e.g. sph.h=0.01",
            ));
        };
        let key = key.trim();
        let raw = raw.trim();
        let path: Vec<&str> = key.split('.').collect();
        if path.iter().any(|p| p.is_empty()) {
            return Err(command_line_error(
                file,
                key,
                raw,
                "a dotted key such as sph.h or viscosity.zeta",
            ));
        }
        let value = parse_value(raw);
        let mut table = &mut *doc;
        for part in &path[..path.len() - 1] {
            let entry = table
                .entry((*part).to_owned())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            table = match entry {
                toml::Value::Table(t) => t,
                _ => {
                    return Err(command_line_error(
                        file,
                        key,
                        raw,
                        &format!("`{part}` is a value, not a table, so it has no sub-keys"),
                    ));
                }
            };
        }
        table.insert(path[path.len() - 1].to_owned(), value);
        keys.push(key.to_owned());
    }
    Ok(keys)
}

fn parse_value(raw: &str) -> toml::Value {
    let wrapped = format!("v = {raw}");
    match wrapped.parse::<toml::Table>() {
        Ok(mut t) => t
            .remove("v")
            .unwrap_or_else(|| toml::Value::String(raw.to_owned())),
        Err(_) => toml::Value::String(raw.to_owned()),
    }
}

fn command_line_error(file: &str, key: &str, value: &str, valid: &str) -> SceneError {
    SceneError {
        file: file.to_owned(),
        problems: vec![SceneProblem {
            key: key.to_owned(),
            value: value.to_owned(),
            valid: valid.to_owned(),
            from_command_line: true,
        }],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_nested_keys_with_typed_values() {
        let mut doc: toml::Table = "[sph]\nh = 0.01\n".parse().unwrap();
        let keys = apply(
            &mut doc,
            &[
                "sph.h=0.02".into(),
                "viscosity.kind=monaghan".into(),
                "eos.pressure=false".into(),
            ],
            "x.toml",
        )
        .unwrap();
        assert_eq!(keys, ["sph.h", "viscosity.kind", "eos.pressure"]);
        assert_eq!(doc["sph"]["h"].as_float(), Some(0.02));
        assert_eq!(doc["viscosity"]["kind"].as_str(), Some("monaghan"));
        assert_eq!(doc["eos"]["pressure"].as_bool(), Some(false));
    }

    #[test]
    fn rejects_malformed_overrides() {
        let mut doc = toml::Table::new();
        let e = apply(&mut doc, &["sph.h".into()], "x.toml").unwrap_err();
        assert!(e.to_string().contains("key=value"), "{e}");
        let mut doc: toml::Table = "name = \"a\"".parse().unwrap();
        let e = apply(&mut doc, &["name.x=1".into()], "x.toml").unwrap_err();
        assert!(e.to_string().contains("not a table"), "{e}");
    }
}
