//! A NetCDF file in words, for `roche info`.

use std::fmt::Write;
use std::path::Path;

use crate::format::{detect, read_kind};
use crate::{AttrValue, Dataset, IoError, Variable};

/// How many numbers of a list attribute are shown before it is abbreviated.
const LIST_SHOWN: usize = 8;

/// Describes the NetCDF file at `path` in words: its format, each dimension with its
/// size, each variable with its dimensions, `long_name`, `units` and range (or value, for
/// a scalar), and the global attributes. Any format [`read_dataset`] reads is accepted.
///
/// [`read_dataset`]: crate::read_dataset
pub fn describe(path: &Path) -> Result<String, IoError> {
    let (kind, file) = detect(path)?;
    let ds = read_kind(path, kind, file)?;
    Ok(render(path, kind.describe(), &ds))
}

fn render(path: &Path, format: &str, ds: &Dataset) -> String {
    let mut out = String::new();
    // Writing to a String cannot fail.
    let _ = writeln!(out, "File: {}", path.display());
    let _ = writeln!(out, "Format: {format}");

    if ds.dims.is_empty() {
        out.push_str("Dimensions: none\n");
    } else {
        out.push_str("Dimensions:\n");
        for (name, size) in &ds.dims {
            let _ = writeln!(out, "  {name}: {size}");
        }
    }

    if ds.vars.is_empty() {
        out.push_str("Variables: none\n");
    } else {
        out.push_str("Variables:\n");
        for var in &ds.vars {
            let _ = writeln!(out, "  {}", variable_line(var));
        }
    }

    if ds.attrs.is_empty() {
        out.push_str("Global attributes: none\n");
    } else {
        out.push_str("Global attributes:\n");
        for (name, value) in &ds.attrs {
            let _ = writeln!(out, "  {name}: {}", attr_text(value));
        }
    }
    out
}

/// `x(particle) — x position, units "1"; 5000 values from -1.2 to 1.3`.
fn variable_line(var: &Variable) -> String {
    let mut line = var.name.clone();
    if !var.dims.is_empty() {
        let _ = write!(line, "({})", var.dims.join(", "));
    }
    let mut about = Vec::new();
    if let Some(long_name) = var.text_attribute("long_name") {
        about.push(long_name.to_owned());
    }
    if let Some(units) = var.attribute("units") {
        about.push(format!("units {}", attr_text(units)));
    }
    if !about.is_empty() {
        let _ = write!(line, " — {}", about.join(", "));
    }
    let _ = write!(line, "; {}", values_text(var));
    line
}

fn values_text(var: &Variable) -> String {
    if var.is_scalar() {
        if let [value] = var.data.as_slice() {
            return format!("scalar, value {}", number(*value));
        }
    }
    let count = var.data.len();
    let values = if count == 1 { "value" } else { "values" };
    let nans = var.data.iter().filter(|v| v.is_nan()).count();
    let mut finite = var.data.iter().copied().filter(|v| !v.is_nan());
    let Some(first) = finite.next() else {
        return if count == 0 {
            "no values".to_owned()
        } else {
            format!("{count} {values}, all NaN")
        };
    };
    let (min, max) = finite.fold((first, first), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let mut text = if min == max {
        format!("{count} {values}, all {}", number(min))
    } else {
        format!("{count} {values} from {} to {}", number(min), number(max))
    };
    if nans > 0 {
        let _ = write!(text, " ({nans} NaN)");
    }
    text
}

fn attr_text(value: &AttrValue) -> String {
    match value {
        AttrValue::Text(text) => format!("\"{}\"", text.escape_debug()),
        AttrValue::F64(value) => number(*value),
        AttrValue::I64(value) => value.to_string(),
        AttrValue::F64s(values) => {
            let shown: Vec<String> = values.iter().take(LIST_SHOWN).map(|v| number(*v)).collect();
            if values.len() > LIST_SHOWN {
                format!("[{}, … ({} numbers)]", shown.join(", "), values.len())
            } else {
                format!("[{}]", shown.join(", "))
            }
        }
    }
}

/// A number to six significant digits, like C's `%g`.
fn number(x: f64) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    if x == 0.0 {
        return "0".to_owned();
    }
    let rounded = format!("{x:.5e}");
    let (mantissa, exponent) = rounded.split_once('e').unwrap_or((&rounded, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    if (-4..6).contains(&exponent) {
        let decimals = usize::try_from(5 - exponent).unwrap_or(0);
        trim_fraction(&format!("{x:.decimals$}")).to_owned()
    } else {
        format!("{}e{exponent}", trim_fraction(mantissa))
    }
}

fn trim_fraction(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_like_percent_g() {
        assert_eq!(number(0.0), "0");
        assert_eq!(number(1.0), "1");
        assert_eq!(number(-1.25), "-1.25");
        assert_eq!(number(12.566370614359172), "12.5664");
        assert_eq!(number(123456.7), "123457");
        assert_eq!(number(999999.7), "1e6");
        assert_eq!(number(1.5e-7), "1.5e-7");
        assert_eq!(number(2.0e10), "2e10");
        assert_eq!(number(0.000123456), "0.000123456");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(number(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn render_in_words() {
        let mut ds = Dataset::new();
        ds.add_dim("particle", 3);
        ds.add_var("time", &[], vec![std::f64::consts::TAU])
            .attr("long_name", "simulation time")
            .attr("units", "1");
        ds.add_var("x", &["particle"], vec![-1.0, f64::NAN, 2.5])
            .attr("long_name", "x position");
        ds.add_var("m", &["particle"], vec![0.5; 3]);
        ds.attr("Conventions", "CF-1.8").attr("n", 7_i64);
        ds.attr("list", (0..10).map(f64::from).collect::<Vec<_>>());
        let text = render(
            Path::new("snap-0001.nc"),
            "NetCDF-3 64-bit offset (CDF-2)",
            &ds,
        );
        let expected = "\
File: snap-0001.nc
Format: NetCDF-3 64-bit offset (CDF-2)
Dimensions:
  particle: 3
Variables:
  time — simulation time, units \"1\"; scalar, value 6.28319
  x(particle) — x position; 3 values from -1 to 2.5 (1 NaN)
  m(particle); 3 values, all 0.5
Global attributes:
  Conventions: \"CF-1.8\"
  n: 7
  list: [0, 1, 2, 3, 4, 5, 6, 7, … (10 numbers)]
";
        assert_eq!(text, expected);
    }

    #[test]
    fn empty_things_are_said_so() {
        let mut ds = Dataset::new();
        ds.add_dim("time", 0);
        ds.add_var("time", &["time"], vec![]);
        let text = render(Path::new("series.nc"), "NetCDF-4 (HDF5)", &ds);
        assert!(text.contains("  time: 0\n"), "{text}");
        assert!(text.contains("time(time); no values"), "{text}");
        assert!(text.contains("Global attributes: none"), "{text}");
    }
}
