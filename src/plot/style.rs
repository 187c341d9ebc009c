//! Shared look of the figures: colours, fonts, axis ranges, tick labels and
//! point decimation.

use plotters::prelude::*;
use plotters::style::TextStyle;

/// Qualitative palette (Tableau 10), for the x/y/z axes, joints and links.
pub(super) const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Colour of series `i` of the palette (cycles).
pub(super) fn palette(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Sequential colour for `u` in [0, 1] (viridis, cut before its pale yellow
/// end so that every shade stays visible on white).
pub(super) fn time_colour(u: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (53.0, 183.0, 121.0),
        (170.0, 200.0, 30.0),
    ];
    let u = if u.is_finite() {
        u.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = u * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let lerp = |p: f64, q: f64| (p + f * (q - p)).round() as u8;
    RGBColor(lerp(a.0, b.0), lerp(a.1, b.1), lerp(a.2, b.2))
}

/// Figure title.
pub(super) fn title_font() -> TextStyle<'static> {
    ("sans-serif", 26).into_font().color(&BLACK)
}

/// Panel caption.
pub(super) fn caption_font() -> TextStyle<'static> {
    ("sans-serif", 19).into_font().color(&BLACK)
}

/// Tick labels.
pub(super) fn label_font() -> TextStyle<'static> {
    ("sans-serif", 15).into_font().color(&BLACK)
}

/// Axis descriptions.
pub(super) fn axis_font() -> TextStyle<'static> {
    ("sans-serif", 17).into_font().color(&BLACK)
}

/// Legend entries.
pub(super) fn legend_font() -> TextStyle<'static> {
    ("sans-serif", 15).into_font().color(&BLACK)
}

/// Finite minimum and maximum of `values`, `None` when there is none.
pub(super) fn bounds(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// An axis range around `bounds` with 5 % padding; a degenerate or missing
/// range becomes a small one around its value.
pub(super) fn padded(bounds: Option<(f64, f64)>) -> (f64, f64) {
    let (lo, hi) = bounds.unwrap_or((0.0, 1.0));
    let span = hi - lo;
    let min_span = 1e-9_f64.max(lo.abs().max(hi.abs()) * 1e-6);
    if span < min_span {
        let mid = 0.5 * (lo + hi);
        let half = 0.5 * min_span.max(mid.abs() * 1e-3).max(1e-6);
        return (mid - half, mid + half);
    }
    (lo - 0.05 * span, hi + 0.05 * span)
}

/// A range of `span` centred on the middle of `bounds`.
pub(super) fn centred(bounds: Option<(f64, f64)>, span: f64) -> (f64, f64) {
    let (lo, hi) = bounds.unwrap_or((0.0, 0.0));
    let mid = 0.5 * (lo + hi);
    (mid - 0.5 * span, mid + 0.5 * span)
}

/// A tick label with as many decimals as a range of `span` needs.
pub(super) fn tick(v: f64, span: f64) -> String {
    let decimals = if span > 0.0 && span.is_finite() {
        (1.0 - span.log10().floor()).clamp(0.0, 9.0) as usize
    } else {
        3
    };
    let s = format!("{v:.decimals$}");
    // "-0.000" reads as a sign error.
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// About `2 * buckets` points of `points` (sorted by x): the first and the
/// last, and each bucket's smallest and largest y in order, so peaks survive.
pub(super) fn decimate(points: &[(f64, f64)], buckets: usize) -> Vec<(f64, f64)> {
    if buckets == 0 || points.len() <= 2 * buckets + 2 {
        return points.to_vec();
    }
    let per = points.len().div_ceil(buckets);
    let mut out = Vec::with_capacity(2 * buckets + 2);
    out.push(points[0]);
    for chunk in points.chunks(per) {
        let (mut lo, mut hi) = (0, 0);
        for (i, p) in chunk.iter().enumerate() {
            if p.1 < chunk[lo].1 {
                lo = i;
            }
            if p.1 > chunk[hi].1 {
                hi = i;
            }
        }
        let (a, b) = (lo.min(hi), lo.max(hi));
        for k in [a, b] {
            if out.last() != Some(&chunk[k]) {
                out.push(chunk[k]);
            }
        }
    }
    if let (Some(last), Some(kept)) = (points.last(), out.last()) {
        if kept != last {
            out.push(*last);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_the_extremes_and_the_ends() {
        let pts: Vec<(f64, f64)> = (0..10_000)
            .map(|i| (i as f64, if i == 4321 { 9.0 } else { (i as f64).sin() }))
            .collect();
        let d = decimate(&pts, 500);
        assert!(d.len() <= 1002);
        assert!(d.contains(&(4321.0, 9.0)));
        assert_eq!(d[0], pts[0]);
        assert_eq!(d.last(), pts.last());
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0));
    }

    #[test]
    fn ranges_never_collapse() {
        let (lo, hi) = padded(Some((0.617, 0.617)));
        assert!(hi > lo && lo < 0.617 && hi > 0.617);
        let (lo, hi) = padded(None);
        assert!(hi > lo);
        let (lo, hi) = padded(Some((0.0, 0.0)));
        assert!(hi > lo);
        assert_eq!(padded(Some((0.0, 10.0))), (-0.5, 10.5));
    }

    #[test]
    fn ticks_have_the_decimals_the_span_needs() {
        assert_eq!(tick(0.6171, 0.4), "0.62");
        assert_eq!(tick(0.6171, 0.004), "0.6171");
        assert_eq!(tick(12.0, 80.0), "12");
        assert_eq!(tick(-0.0001, 0.4), "0.00");
    }

    #[test]
    fn time_colours_run_from_dark_to_light() {
        assert_eq!(time_colour(0.0), RGBColor(68, 1, 84));
        assert_eq!(time_colour(1.0), RGBColor(170, 200, 30));
        assert_eq!(time_colour(f64::NAN), time_colour(0.0));
    }
}
