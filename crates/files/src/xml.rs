//! A guard run before an XML document reaches a recursive parser: urdf-rs's parsers
//! recurse per nested element, so ~20k nested elements overflowed the stack (SIGABRT).

/// Deepest element nesting accepted. A URDF nests 4–5 deep (`robot/link/visual/geometry/
/// mesh`); 64 leaves room for any extension without risking the parser's stack.
pub const MAX_XML_DEPTH: usize = 64;

/// An XML document nests elements deeper than the guard allows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("elements nested more than {max_depth} deep (line {line}, column {column})")]
pub struct XmlDepthError {
    pub max_depth: usize,
    /// Where the first too-deep element starts, 1-based.
    pub line: usize,
    pub column: usize,
}

/// Fails when `text` nests elements deeper than `max_depth`, naming where. Malformed XML
/// passes: the real parser reports it with its own, better message.
pub fn check_xml_depth(text: &str, max_depth: usize) -> Result<(), XmlDepthError> {
    use xmlparser::{ElementEnd, Token};
    let mut depth = 0usize;
    for token in xmlparser::Tokenizer::from(text) {
        let Ok(token) = token else {
            return Ok(());
        };
        match token {
            Token::ElementStart { span, .. } => {
                depth += 1;
                if depth > max_depth {
                    let pos = span.start();
                    let (line, column) = line_column(text, pos);
                    return Err(XmlDepthError {
                        max_depth,
                        line,
                        column,
                    });
                }
            }
            Token::ElementEnd {
                end: ElementEnd::Close(..) | ElementEnd::Empty,
                ..
            } => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    Ok(())
}

fn line_column(text: &str, pos: usize) -> (usize, usize) {
    let before = &text[..pos.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn nested(n: usize) -> String {
        format!(
            "<robot name=\"r\">{}{}</robot>",
            "<a>".repeat(n),
            "</a>".repeat(n)
        )
    }

    #[test]
    fn a_urdf_passes_and_deep_nesting_is_refused_with_its_place() {
        let urdf = "<robot name=\"r\">\n<link name=\"l\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual></link>\n</robot>";
        assert_eq!(check_xml_depth(urdf, MAX_XML_DEPTH), Ok(()));
        assert_eq!(
            check_xml_depth(&nested(MAX_XML_DEPTH - 1), MAX_XML_DEPTH),
            Ok(())
        );
        let e = check_xml_depth(&nested(20_000), MAX_XML_DEPTH).unwrap_err();
        // The 65th element is the 64th <a>: after the 16-character <robot> and 63 <a>.
        let at = 16 + 63 * 3 + 1;
        assert_eq!(
            e,
            XmlDepthError {
                max_depth: 64,
                line: 1,
                column: at
            }
        );
        assert_eq!(
            e.to_string(),
            format!("elements nested more than 64 deep (line 1, column {at})")
        );
    }

    #[test]
    fn empty_elements_do_not_deepen() {
        let flat = format!("<robot>{}</robot>", "<a/>".repeat(10_000));
        assert_eq!(check_xml_depth(&flat, 2), Ok(()));
    }

    #[test]
    fn malformed_xml_is_left_to_the_parser() {
        assert_eq!(check_xml_depth("<robot><<<", 1), Ok(()));
    }
}
