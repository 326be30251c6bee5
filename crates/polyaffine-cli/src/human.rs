//! Numbers and counts as people read them, for the human lines every command prints on
//! stderr: three significant digits without trailing zeros ("29", "5.08", "0.0134"),
//! scientific notation only for very small or very large values ("3.2e-9"), and counts
//! with the right plural ("1 component", "2 components").

use polyaffine::PolyMesh;
use polyaffine::quality::PlanaritySummary;

/// `x` with three significant digits: plain between 1e-3 and 1e6, else `d.dde±N` with
/// trailing zeros dropped; exactly zero is "0".
pub fn number(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return x.to_string();
    }
    let a = x.abs();
    if (1e-3..1e6).contains(&a) {
        let digits = (2 - a.log10().floor() as i32).max(0) as usize;
        trim(&format!("{x:.digits$}"))
    } else {
        let s = format!("{x:.2e}");
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", trim(m)),
            None => s,
        }
    }
}

fn trim(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// A percentage: "29 %", "0.0134 %", "3.2e-9 %".
pub fn percent(x: f64) -> String {
    format!("{} %", number(x))
}

/// "1 component", "3 components".
pub fn count(n: usize, singular: &str) -> String {
    if n == 1 {
        format!("1 {singular}")
    } else {
        format!("{n} {singular}s")
    }
}

/// A count with an irregular plural: "1 vertex", "2 vertices".
pub fn count_of(n: usize, singular: &str, plural: &str) -> String {
    format!("{n} {}", if n == 1 { singular } else { plural })
}

/// Milliseconds: "12 ms", "0.45 ms", "3.4 s".
pub fn duration_ms(ms: f64) -> String {
    if ms >= 1000.0 {
        format!("{} s", number(ms / 1e3))
    } else {
        format!("{} ms", number(ms))
    }
}

/// Whether planarity can be measured on `mesh` at all (it needs a face of degree >= 4:
/// a triangle is always planar).
pub fn planarity_applies(mesh: &PolyMesh) -> bool {
    (0..mesh.num_faces()).any(|f| mesh.faces().degree(f) >= 4)
}

/// "planarity max 5.08 %, mean 0.31 %", or the reason it does not apply.
pub fn planarity(p: &PlanaritySummary, applies: bool) -> String {
    if applies {
        format!("planarity max {}, mean {}", percent(p.max), percent(p.mean))
    } else {
        "planarity does not apply (only triangles, which are always planar)".into()
    }
}

/// "converged" / "not converged".
pub fn converged(c: bool) -> &'static str {
    if c { "converged" } else { "not converged" }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_people_write_them() {
        assert_eq!(number(28.96), "29");
        assert_eq!(number(5.0806), "5.08");
        assert_eq!(number(0.013412), "0.0134");
        assert_eq!(number(1.0), "1");
        assert_eq!(number(123456.0), "123456");
        assert_eq!(number(3.2e-9), "3.2e-9");
        assert_eq!(number(-0.5), "-0.5");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(2.5e7), "2.5e7");
        assert_eq!(percent(28.96), "29 %");
    }

    #[test]
    fn counts_have_the_right_plural() {
        assert_eq!(count(1, "component"), "1 component");
        assert_eq!(count(0, "component"), "0 components");
        assert_eq!(count_of(2, "vertex", "vertices"), "2 vertices");
        assert_eq!(count_of(1, "vertex", "vertices"), "1 vertex");
    }

    #[test]
    fn durations_switch_to_seconds() {
        assert_eq!(duration_ms(12.34), "12.3 ms");
        assert_eq!(duration_ms(3456.0), "3.46 s");
    }
}
