//! Beyond the book: the few words of JSON the page reads (strings, numbers, lists), written
//! by hand because they are this small.

/// `text` as a JSON string, quoted and escaped.
#[must_use]
pub fn string(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if u32::from(c) < 0x20 => out.push_str(&format!("\\u{:04x}", u32::from(c))),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A JSON list of strings.
#[must_use]
pub fn strings<'a>(items: impl IntoIterator<Item = &'a str>) -> String {
    let items: Vec<String> = items.into_iter().map(string).collect();
    format!("[{}]", items.join(","))
}

/// A JSON object from keys and values already written as JSON.
#[must_use]
pub fn object(fields: &[(&str, String)]) -> String {
    let fields: Vec<String> = fields
        .iter()
        .map(|(k, v)| format!("{}:{v}", string(k)))
        .collect();
    format!("{{{}}}", fields.join(","))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quotes_backslashes_and_control_characters_are_escaped() {
        assert_eq!(string("a \"b\" \\ c\n\t"), r#""a \"b\" \\ c\n\u0009""#);
        assert_eq!(strings(["x", "y"]), r#"["x","y"]"#);
        assert_eq!(
            object(&[("n", "1".into()), ("s", string("é"))]),
            r#"{"n":1,"s":"é"}"#
        );
    }
}
