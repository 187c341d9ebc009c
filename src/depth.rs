//! Nesting limits of the documents nullpath reads (URDF and SRDF XML,
//! MoveIt YAML, JSON bodies), checked by a linear scan before a parser
//! sees the text: parsers that recurse per level (urdf-rs, serde) would
//! otherwise overflow the stack on a deep document, and some take time
//! that grows faster than the document's size.
//!
//! The scans never recurse and cost O(size). They measure nesting the way
//! the parsers build it:
//! - XML: element depth (start tags not yet closed);
//! - JSON: open `[` and `{` outside strings;
//! - YAML: block indentation levels and sequence dashes, plus open flow
//!   `[` and `{` outside quotes and comments.
//!
//! A real URDF nests 4 to 6 elements, a MoveIt PlanningScene about 10
//! levels, a task spec about 8: the limits leave ample room.

/// Deepest element nesting of a URDF or SRDF.
pub const MAX_XML_DEPTH: usize = 64;
/// Deepest collection nesting of a YAML document.
pub const MAX_YAML_DEPTH: usize = 64;
/// Deepest array / object nesting of a JSON document.
pub const MAX_JSON_DEPTH: usize = 64;

/// A document nests deeper than its limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("nested deeper than {limit} levels (at line {line})")]
pub struct TooDeep {
    /// The limit exceeded.
    pub limit: usize,
    /// The 1-based line where the nesting passed the limit.
    pub line: usize,
}

fn line_at(text: &[u8], at: usize) -> usize {
    1 + text[..at].iter().filter(|&&b| b == b'\n').count()
}

/// Check an XML document's element depth; stops at the first level past
/// `limit`. Comments, CDATA, processing instructions and declarations
/// are skipped; the text is not otherwise validated (the parser does it).
///
/// # Errors
/// [`TooDeep`] when an element opens at depth `limit + 1`.
pub fn check_xml(text: &str, limit: usize) -> Result<(), TooDeep> {
    let b = text.as_bytes();
    let find = |from: usize, pat: &[u8]| -> usize {
        b[from.min(b.len())..]
            .windows(pat.len())
            .position(|w| w == pat)
            .map_or(b.len(), |p| from + p + pat.len())
    };
    let mut depth = 0usize;
    let mut i = 0;
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = find(i + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = find(i + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = find(i + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            i = find(i + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = find(i + 2, b">");
        } else {
            // A start tag: to its '>' outside quoted attribute values.
            let start = i;
            let mut j = i + 1;
            let mut quote = None;
            while j < b.len() {
                match (quote, b[j]) {
                    (None, b'"' | b'\'') => quote = Some(b[j]),
                    (Some(q), c) if c == q => quote = None,
                    (None, b'>') => break,
                    _ => {}
                }
                j += 1;
            }
            let self_closing = j > 0 && j < b.len() && b[j - 1] == b'/';
            if !self_closing {
                depth += 1;
                if depth > limit {
                    return Err(TooDeep {
                        limit,
                        line: line_at(b, start),
                    });
                }
            }
            i = j + 1;
        }
    }
    Ok(())
}

/// Check a JSON document's nesting of arrays and objects.
///
/// # Errors
/// [`TooDeep`] when a collection opens at depth `limit + 1`.
pub fn check_json(text: &str, limit: usize) -> Result<(), TooDeep> {
    let b = text.as_bytes();
    let mut depth = 0usize;
    let mut in_string = false;
    let mut escaped = false;
    for (i, &c) in b.iter().enumerate() {
        if in_string {
            match (escaped, c) {
                (true, _) => escaped = false,
                (false, b'\\') => escaped = true,
                (false, b'"') => in_string = false,
                _ => {}
            }
            continue;
        }
        match c {
            b'"' => in_string = true,
            b'[' | b'{' => {
                depth += 1;
                if depth > limit {
                    return Err(TooDeep {
                        limit,
                        line: line_at(b, i),
                    });
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    Ok(())
}

/// Check a YAML document's nesting: block levels (an indentation stack,
/// one more level per sequence dash that opens a line's content) plus
/// open flow collections. Quoted scalars and comments are skipped; a
/// bracket in a plain or block scalar counts (an over-estimate that only
/// matters past 64 unclosed brackets).
///
/// # Errors
/// [`TooDeep`] when the nesting reaches `limit + 1`.
pub fn check_yaml(text: &str, limit: usize) -> Result<(), TooDeep> {
    let mut indents: Vec<usize> = Vec::new();
    let mut flow = 0usize;
    let mut quote: Option<u8> = None;
    for (n, line) in text.lines().enumerate() {
        let b = line.as_bytes();
        let too_deep = || TooDeep { limit, line: n + 1 };
        let mut i = 0;
        if flow == 0 && quote.is_none() {
            let indent = b.iter().take_while(|&&c| c == b' ').count();
            let content = &b[indent..];
            if content.is_empty() || content[0] == b'#' {
                continue;
            }
            while indents.last().is_some_and(|&top| top >= indent) {
                indents.pop();
            }
            indents.push(indent);
            // "- - - a": each dash opens one more level.
            let mut dashes = 0;
            let mut k = indent;
            while k + 1 < b.len() && b[k] == b'-' && (b[k + 1] == b' ' || b[k + 1] == b'\t') {
                dashes += 1;
                k += 2;
                while k < b.len() && b[k] == b' ' {
                    k += 1;
                }
            }
            if k + 1 == b.len() && b[k] == b'-' {
                dashes += 1;
            }
            if indents.len() + dashes > limit {
                return Err(too_deep());
            }
            i = k;
        }
        let block = indents.len();
        while i < b.len() {
            let c = b[i];
            match quote {
                Some(b'\'') => {
                    if c == b'\'' {
                        if b.get(i + 1) == Some(&b'\'') {
                            i += 1;
                        } else {
                            quote = None;
                        }
                    }
                }
                Some(_) => match c {
                    b'\\' => i += 1,
                    b'"' => quote = None,
                    _ => {}
                },
                None => match c {
                    b'\'' | b'"' => quote = Some(c),
                    b'#' if i == 0 || b[i - 1] == b' ' || b[i - 1] == b'\t' => break,
                    b'[' | b'{' => {
                        flow += 1;
                        if block + flow > limit {
                            return Err(too_deep());
                        }
                    }
                    b']' | b'}' => flow = flow.saturating_sub(1),
                    _ => {}
                },
            }
            i += 1;
        }
        // A single-quoted scalar ends at its line in block context here
        // only if it was never closed: keep the state (multi-line scalars).
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn nested(open: &str, close: &str, n: usize) -> String {
        format!("{}{}", open.repeat(n), close.repeat(n))
    }

    #[test]
    fn xml_depth_is_counted_and_limited() {
        let urdf = r#"<?xml version="1.0"?>
<!-- a comment with <tags> -->
<robot name="r"><link name="a"><visual><geometry><box size="1 1 1"/></geometry></visual></link>
<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint><link name="b"/></robot>"#;
        assert!(check_xml(urdf, 4).is_ok());
        assert_eq!(check_xml(urdf, 3), Err(TooDeep { limit: 3, line: 3 }));
        let deep = format!(r#"<robot name="r">{}</robot>"#, nested("<x>", "</x>", 5000));
        assert_eq!(check_xml(&deep, 64).unwrap_err().limit, 64);
        assert!(check_xml(&nested("<x>", "</x>", 64), 64).is_ok());
        assert!(check_xml(&nested("<x>", "</x>", 65), 64).is_err());
        // Self-closing tags and '>' inside attribute values do not nest.
        let flat = r#"<a>"#.to_string() + &r#"<b v="1>2"/>"#.repeat(1000) + "</a>";
        assert!(check_xml(&flat, 1).is_ok());
    }

    #[test]
    fn json_depth_skips_strings() {
        assert!(check_json(r#"{"a": [1, {"b": "[[[[[[["}]}"#, 3).is_ok());
        assert!(check_json(r#"{"a": [1, {"b": [2]}]}"#, 3).is_err());
        assert!(check_json(r#"{"a": "\"[[[["}"#, 1).is_ok());
        assert!(check_json(&nested("[", "]", 100_000), 64).is_err());
        assert!(check_json(&nested("[", "]", 64), 64).is_ok());
    }

    #[test]
    fn yaml_depth_counts_blocks_dashes_and_flow() {
        let scene = "name: s\nworld:\n  collision_objects:\n    - id: box\n      primitives:\n        - type: 1\n          dimensions: [0.1, 0.2, 0.3]\n# [[[[ a comment\n    - id: 'quoted [[[['\n";
        // name / world / collision_objects / - id / primitives / - type /
        // dimensions: [...]: 7 levels.
        assert!(check_yaml(scene, 7).is_ok());
        assert_eq!(check_yaml(scene, 6), Err(TooDeep { limit: 6, line: 7 }));
        assert!(check_yaml(&nested("[", "]", 250_000), 64).is_err());
        assert!(check_yaml(&nested("{a: ", "}", 50_000), 64).is_err());
        assert!(check_yaml(&nested("[", "]", 63), 64).is_ok());
        // Block nesting by indentation, and "- - -" sequences.
        let deep: String = (0..70)
            .map(|k| format!("{}k{k}:\n", " ".repeat(k)))
            .collect();
        assert!(check_yaml(&deep, 64).is_err());
        assert!(check_yaml(&deep, 70).is_ok());
        assert!(check_yaml(&format!("{}a\n", "- ".repeat(70)), 64).is_err());
        // Dedent pops levels: a long flat document is shallow.
        let flat = "a:\n  b: 1\n".repeat(10_000);
        assert!(check_yaml(&flat, 2).is_ok());
    }
}
