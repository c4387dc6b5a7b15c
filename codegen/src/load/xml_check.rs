//! Locating malformed XML: `urdf-rs` does not always say where a document
//! breaks ("No elements found" for a truncated file), so when it fails, a
//! pass of `xml-rs` (already in the dependency tree through `urdf-rs`'s
//! `serde-xml-rs`) finds the first well-formedness error and its position.

/// The first well-formedness error of an XML document, by `xml-rs`: its
/// 1-based line and column and the reason; `None` for a well-formed one.
pub fn xml_error(source: &str) -> Option<(usize, usize, String)> {
    use xml::common::Position;
    let reader = xml::reader::EventReader::new_with_config(
        source.as_bytes(),
        xml::ParserConfig::new().ignore_comments(true).coalesce_characters(false),
    );
    for event in reader {
        match event {
            Ok(xml::reader::XmlEvent::EndDocument) => return None,
            Ok(_) => {}
            Err(e) => {
                let p = e.position();
                let reason = e.msg().to_string();
                return Some((p.row as usize + 1, p.column as usize + 1, reason));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::xml_error;

    #[test]
    fn finds_the_line_and_column() {
        assert_eq!(xml_error("<robot name=\"x\">\n  <link name=\"a\"/>\n</robot>\n"), None);
        let (line, column, reason) = xml_error("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n").unwrap();
        // The column is where the parser stands: after `</robot`.
        assert_eq!((line, column), (3, 8), "{reason}");
        assert!(reason.contains("robot != link"), "{reason}");
        let (line, _, reason) = xml_error("<robot name=\"x\">\n  <link name=\"a\"/>\n").unwrap();
        assert_eq!(line, 3, "{reason}");
        assert!(reason.contains("Unexpected end of stream"), "{reason}");
    }
}
