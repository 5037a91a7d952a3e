//! Lesson state in a URL query: `?lesson=manipulability_planar&robot=3r&q=0,90,0`.
//!
//! Parsing never fails as a whole and never panics: every parameter that cannot be used becomes a
//! [`ParamIssue`] saying which one and why, and the lesson keeps its default for it. Sizes are bounded
//! ([`MAX_QUERY_LEN`], [`MAX_VALUE_LEN`], [`MAX_PARAMS`], [`MAX_LIST_LEN`]) so that a pasted URL of
//! any length costs nothing.
//!
//! Values are written with [`encode`]: keys and values are percent-encoded except for the characters
//! that are safe and readable in a query (`A–Z a–z 0–9 - _ . , ~`).

use std::fmt::Write as _;

/// Longest query string read (bytes after `?`); a longer one is ignored entirely.
pub const MAX_QUERY_LEN: usize = 4096;
/// Longest single value read, in bytes after decoding; a longer one is ignored.
pub const MAX_VALUE_LEN: usize = 512;
/// Most parameters read from one query; the rest are ignored.
pub const MAX_PARAMS: usize = 64;
/// Most numbers accepted in one list value (`q=…`).
pub const MAX_LIST_LEN: usize = 64;

/// A URL parameter that was not used, and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParamIssue {
    /// The parameter name (possibly shortened for display).
    pub name: String,
    /// The value given (shortened for display).
    pub value: String,
    /// Why it was ignored, as a sentence fragment: "is not a number".
    pub reason: String,
}

impl ParamIssue {
    /// An issue for `name=value`; both are shortened to 40 characters for display.
    pub fn new(name: &str, value: &str, reason: impl Into<String>) -> Self {
        Self {
            name: shorten(name, 40),
            value: shorten(value, 40),
            reason: reason.into(),
        }
    }
}

impl std::fmt::Display for ParamIssue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.value.is_empty() {
            write!(f, "`{}` was ignored: {}", self.name, self.reason)
        } else {
            write!(
                f,
                "`{}={}` was ignored: {}",
                self.name, self.value, self.reason
            )
        }
    }
}

fn shorten(s: &str, max_chars: usize) -> String {
    if s.chars().count() <= max_chars {
        s.to_owned()
    } else {
        let mut out: String = s.chars().take(max_chars).collect();
        out.push('…');
        out
    }
}

/// A parsed query: `key=value` pairs in order, first occurrence of each key only.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Query {
    pairs: Vec<(String, String)>,
}

impl Query {
    /// Parses a query string (with or without the leading `?`), percent-decoding keys and values and
    /// reading `+` as a space. Returns the usable pairs and the issues found.
    ///
    /// ```
    /// use rbot_lessons::url_state::Query;
    /// let (q, issues) = Query::parse("?lesson=manipulability_planar&q=0%2C90&q=1");
    /// assert_eq!(q.get("q"), Some("0,90"));
    /// assert_eq!(issues.len(), 1); // the repeated `q`
    /// ```
    pub fn parse(query: &str) -> (Self, Vec<ParamIssue>) {
        let query = query.strip_prefix('?').unwrap_or(query);
        let query = query.split('#').next().unwrap_or("");
        let mut issues = Vec::new();
        if query.len() > MAX_QUERY_LEN {
            issues.push(ParamIssue::new(
                "(query)",
                "",
                format!(
                    "the query is {} bytes long; at most {MAX_QUERY_LEN} are read, so all of it was ignored",
                    query.len()
                ),
            ));
            return (Self::default(), issues);
        }
        let mut pairs: Vec<(String, String)> = Vec::new();
        for (count, part) in query.split('&').filter(|p| !p.is_empty()).enumerate() {
            if count >= MAX_PARAMS {
                issues.push(ParamIssue::new(
                    "(query)",
                    "",
                    format!("only the first {MAX_PARAMS} parameters are read"),
                ));
                break;
            }
            let (raw_key, raw_value) = part.split_once('=').unwrap_or((part, ""));
            let (Some(key), Some(value)) = (percent_decode(raw_key), percent_decode(raw_value))
            else {
                issues.push(ParamIssue::new(
                    raw_key,
                    raw_value,
                    "it is not valid percent-encoded UTF-8",
                ));
                continue;
            };
            if value.len() > MAX_VALUE_LEN {
                issues.push(ParamIssue::new(
                    &key,
                    &value,
                    format!("the value is longer than {MAX_VALUE_LEN} bytes"),
                ));
                continue;
            }
            if pairs.iter().any(|(k, _)| *k == key) {
                issues.push(ParamIssue::new(
                    &key,
                    &value,
                    "the parameter appears more than once; the first one is used",
                ));
                continue;
            }
            pairs.push((key, value));
        }
        (Self { pairs }, issues)
    }

    /// A query from pairs (no decoding).
    pub fn from_pairs(pairs: Vec<(String, String)>) -> Self {
        Self { pairs }
    }

    /// The value of `key`, if present.
    pub fn get(&self, key: &str) -> Option<&str> {
        self.pairs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// All pairs in order.
    pub fn pairs(&self) -> &[(String, String)] {
        &self.pairs
    }

    /// `true` if there are no parameters.
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }
}

/// Encodes pairs as a query string without the leading `?`: `a=1&b=x%20y`.
///
/// ```
/// use rbot_lessons::url_state::encode;
/// let pairs = vec![("q".to_owned(), "0,90".to_owned()), ("t".to_owned(), "a b".to_owned())];
/// assert_eq!(encode(&pairs), "q=0,90&t=a%20b");
/// ```
pub fn encode(pairs: &[(String, String)]) -> String {
    let mut out = String::new();
    for (i, (k, v)) in pairs.iter().enumerate() {
        if i > 0 {
            out.push('&');
        }
        percent_encode_into(&mut out, k);
        out.push('=');
        percent_encode_into(&mut out, v);
    }
    out
}

fn percent_encode_into(out: &mut String, s: &str) {
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'_' | b'.' | b',' | b'~') {
            out.push(char::from(b));
        } else {
            // Writing to a String cannot fail.
            write!(out, "%{b:02X}").ok();
        }
    }
}

/// Decodes `%XX` escapes and `+` (space); `None` for a malformed escape or invalid UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'%' => {
                let hex = bytes.get(i + 1..i + 3)?;
                if !hex.iter().all(u8::is_ascii_hexdigit) {
                    return None;
                }
                let hex = std::str::from_utf8(hex).ok()?;
                out.push(u8::from_str_radix(hex, 16).ok()?);
                i += 3;
            }
            b'+' => {
                out.push(b' ');
                i += 1;
            }
            b => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8(out).ok()
}

/// Formats a number for a URL: at most `decimals` decimals, trailing zeros and a trailing `.` removed,
/// `-0` written as `0`.
///
/// ```
/// use rbot_lessons::url_state::format_number;
/// assert_eq!(format_number(90.0, 6), "90");
/// assert_eq!(format_number(-12.5, 6), "-12.5");
/// assert_eq!(format_number(1.0 / 3.0, 4), "0.3333");
/// assert_eq!(format_number(-0.00001, 3), "0");
/// ```
pub fn format_number(x: f64, decimals: usize) -> String {
    let mut s = format!("{x:.decimals$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        "0".clone_into(&mut s);
    }
    s
}

/// Formats a list of numbers, comma separated, with [`format_number`].
pub fn format_list(values: impl IntoIterator<Item = f64>, decimals: usize) -> String {
    values
        .into_iter()
        .map(|v| format_number(v, decimals))
        .collect::<Vec<_>>()
        .join(",")
}

/// Parses one finite number within `range` (inclusive).
///
/// # Errors
/// A reason for a [`ParamIssue`]: not a number, not finite, or out of range.
pub fn parse_number(value: &str, range: std::ops::RangeInclusive<f64>) -> Result<f64, String> {
    let v: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("“{}” is not a number", shorten(value, 20)))?;
    if !v.is_finite() {
        return Err("the value is not a finite number".to_owned());
    }
    if !range.contains(&v) {
        return Err(format!(
            "{} is outside the allowed range {} to {}",
            format_number(v, 6),
            format_number(*range.start(), 6),
            format_number(*range.end(), 6)
        ));
    }
    Ok(v)
}

/// Parses a comma-separated list of exactly `expected_len` finite numbers, each within `range`.
///
/// # Errors
/// A reason for a [`ParamIssue`]: too long, wrong length, or which entry is bad and why.
pub fn parse_list(
    value: &str,
    expected_len: usize,
    range: std::ops::RangeInclusive<f64>,
) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = value.split(',').collect();
    if parts.len() > MAX_LIST_LEN {
        return Err(format!("the list has more than {MAX_LIST_LEN} entries"));
    }
    if parts.len() != expected_len {
        return Err(format!(
            "expected {expected_len} comma-separated numbers, got {}",
            parts.len()
        ));
    }
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| parse_number(p, range.clone()).map_err(|e| format!("entry {}: {e}", i + 1)))
        .collect()
}

/// Reads `key=` from `query` (if present) with `parse`; a value that cannot be parsed becomes a
/// [`ParamIssue`] with `parse`'s reason, and `None` is returned so the lesson keeps its default.
pub fn read_param<T>(
    query: &Query,
    key: &str,
    issues: &mut Vec<ParamIssue>,
    parse: impl FnOnce(&str) -> Result<T, String>,
) -> Option<T> {
    let value = query.get(key)?;
    match parse(value) {
        Ok(x) => Some(x),
        Err(e) => {
            issues.push(ParamIssue::new(key, value, e));
            None
        }
    }
}

/// Reads `key=` as a list of exactly `len` numbers within `range` ([`parse_list`]); a bad value is
/// reported as “`what`: reason”.
pub fn read_list(
    query: &Query,
    key: &str,
    len: usize,
    range: std::ops::RangeInclusive<f64>,
    what: &str,
    issues: &mut Vec<ParamIssue>,
) -> Option<Vec<f64>> {
    read_param(query, key, issues, |v| {
        parse_list(v, len, range).map_err(|e| format!("{what}: {e}"))
    })
}

/// Applies `key=` (three numbers within `range`, e.g. a point or an axis) to `target`, or reports
/// why it was ignored as “`what`: reason”.
pub fn read_vec3(
    query: &Query,
    key: &str,
    range: std::ops::RangeInclusive<f64>,
    what: &str,
    target: &mut [f64; 3],
    issues: &mut Vec<ParamIssue>,
) {
    if let Some(x) = read_list(query, key, 3, range, what, issues) {
        target.copy_from_slice(&x);
    }
}

/// Applies `key=` (one number within `range`) to `target`, or reports why it was ignored as
/// “`what`: reason”.
pub fn read_number(
    query: &Query,
    key: &str,
    range: std::ops::RangeInclusive<f64>,
    what: &str,
    target: &mut f64,
    issues: &mut Vec<ParamIssue>,
) {
    if let Some(x) = read_param(query, key, issues, |v| {
        parse_number(v, range).map_err(|e| format!("{what}: {e}"))
    }) {
        *target = x;
    }
}

/// Applies the on/off parameter `key=` (`1`/`true` or `0`/`false`) to `target`, or reports that it
/// must be 0 or 1.
pub fn read_flag(query: &Query, key: &str, target: &mut bool, issues: &mut Vec<ParamIssue>) {
    if let Some(x) = read_param(query, key, issues, |v| match v {
        "1" | "true" => Ok(true),
        "0" | "false" => Ok(false),
        _ => Err("must be 0 or 1".to_owned()),
    }) {
        *target = x;
    }
}

/// Reads `key=` as one of `choices` (`(text, value)` pairs, compared after trimming); anything else
/// is reported with the list of accepted texts ("must be space or body", "must be one of a, b, …").
///
/// ```
/// use rbot_lessons::url_state::{read_choice, Query};
/// let (q, _) = Query::parse("form=body&mode=7");
/// let mut issues = Vec::new();
/// let forms = [("space", 0), ("body", 1)];
/// assert_eq!(read_choice(&q, "form", &forms, &mut issues), Some(1));
/// assert_eq!(read_choice(&q, "mode", &forms, &mut issues), None);
/// assert_eq!(issues[0].reason, "must be space or body");
/// ```
pub fn read_choice<T: Copy>(
    query: &Query,
    key: &str,
    choices: &[(&str, T)],
    issues: &mut Vec<ParamIssue>,
) -> Option<T> {
    read_param(query, key, issues, |v| {
        let v = v.trim();
        choices
            .iter()
            .find(|(text, _)| *text == v)
            .map(|&(_, value)| value)
            .ok_or_else(|| choice_reason(choices.iter().map(|(text, _)| *text)))
    })
}

/// "must be a or b", "must be a, b or c" (up to four choices), "must be one of a, b, c, d, e".
pub fn choice_reason<'a>(texts: impl IntoIterator<Item = &'a str>) -> String {
    let texts: Vec<&str> = texts.into_iter().collect();
    match texts.as_slice() {
        [] => "no value is accepted".to_owned(),
        [one] => format!("must be {one}"),
        [init @ .., last] if texts.len() <= 4 => format!("must be {} or {last}", init.join(", ")),
        all => format!("must be one of {}", all.join(", ")),
    }
}

/// Reads `key=` as `len` angles in degrees within `range_deg` ([`parse_list`]) and returns them in
/// radians; a bad value is reported as “`what`: reason”. The inverse of [`angles_to_param`].
///
/// ```
/// use rbot_lessons::url_state::{angles_to_param, read_angles_deg, Query};
/// let q = Query::from_pairs(vec![("q".into(), angles_to_param(&[std::f64::consts::FRAC_PI_2, 0.0], 4))]);
/// let mut issues = Vec::new();
/// let rad = read_angles_deg(&q, "q", 2, -360.0..=360.0, "joint angles (degrees)", &mut issues).unwrap();
/// assert!((rad[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12 && rad[1] == 0.0);
/// ```
pub fn read_angles_deg(
    query: &Query,
    key: &str,
    len: usize,
    range_deg: std::ops::RangeInclusive<f64>,
    what: &str,
    issues: &mut Vec<ParamIssue>,
) -> Option<Vec<f64>> {
    read_list(query, key, len, range_deg, what, issues)
        .map(|deg| deg.into_iter().map(f64::to_radians).collect())
}

/// Angles given in radians, written in degrees with `decimals` decimals ([`format_list`]): what
/// [`read_angles_deg`] reads back.
pub fn angles_to_param(rad: &[f64], decimals: usize) -> String {
    format_list(rad.iter().map(|a| a.to_degrees()), decimals)
}

/// A state's URL parameters, each written only when it differs from what the default state
/// writes (links leave defaults out), ending with `seed=` and `cam=`.
///
/// ```
/// use rbot_lessons::url_state::ChangedParams;
/// let mut out = ChangedParams::default();
/// out.number("h", 0.25, 0.0);
/// out.vec3("q", &[0.0, 0.0, 0.0], &[0.0, 0.0, 0.0]);
/// assert_eq!(out.into_pairs(), vec![("h".to_owned(), "0.25".to_owned())]);
/// ```
#[derive(Debug, Default)]
pub struct ChangedParams(Vec<(String, String)>);

impl ChangedParams {
    /// Appends `key=now` unless `now` is `default`.
    pub fn text(&mut self, key: &str, now: String, default: impl AsRef<str>) {
        if now != default.as_ref() {
            self.0.push((key.to_owned(), now));
        }
    }

    /// Appends `key=value` whatever it is.
    pub fn set(&mut self, key: &str, value: String) {
        self.0.push((key.to_owned(), value));
    }

    /// Appends `seed=` unless it is the default ([`ExerciseSeed::push_param`](crate::exercise::ExerciseSeed::push_param)).
    pub fn seed(&mut self, seed: crate::exercise::ExerciseSeed) {
        seed.push_param(&mut self.0);
    }

    /// Appends `cam=` if `camera` differs from `home` ([`crate::space::push_camera`]).
    pub fn camera(
        &mut self,
        camera: &rbot_scene::view3d::OrbitCamera,
        home: &rbot_scene::view3d::OrbitCamera,
    ) {
        crate::space::push_camera(&mut self.0, camera, home);
    }

    /// A number, with at most four decimals.
    pub fn number(&mut self, key: &str, now: f64, default: f64) {
        self.text(key, format_number(now, 4), format_number(default, 4));
    }

    /// Three coordinates, `x,y,z` with at most four decimals.
    pub fn vec3(&mut self, key: &str, now: &[f64; 3], default: &[f64; 3]) {
        let list = |v: &[f64; 3]| format_list(v.iter().copied(), 4);
        self.text(key, list(now), list(default));
    }

    /// The pairs written so far.
    pub fn into_pairs(self) -> Vec<(String, String)> {
        self.0
    }

    /// The pairs, after `seed=` unless it is the default and `cam=` only when the camera has moved
    /// from `home`.
    pub fn finish(
        mut self,
        seed: crate::exercise::ExerciseSeed,
        camera: &rbot_scene::view3d::OrbitCamera,
        home: &rbot_scene::view3d::OrbitCamera,
    ) -> Vec<(String, String)> {
        self.seed(seed);
        self.camera(camera, home);
        self.0
    }
}

/// Reads `seed=` and `cam=` into `seed` and `camera`; a bad value is an issue and ignored.
pub fn read_seed_and_camera(
    query: &Query,
    seed: &mut crate::exercise::ExerciseSeed,
    camera: &mut rbot_scene::view3d::OrbitCamera,
    issues: &mut Vec<ParamIssue>,
) {
    seed.read_param(query, issues);
    if let Some(c) = crate::space::read_camera(query, issues) {
        *camera = c;
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    #[test]
    fn round_trips_through_encode_and_parse() {
        let pairs = vec![
            ("lesson".to_owned(), "manipulability_planar".to_owned()),
            ("q".to_owned(), "0,-90.5,1e-3".to_owned()),
            ("note".to_owned(), "θ & ω = 1/2 +x".to_owned()),
        ];
        let (q, issues) = Query::parse(&encode(&pairs));
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(q.pairs(), pairs.as_slice());
    }

    #[test]
    fn bad_input_becomes_issues_not_panics() {
        let (q, issues) = Query::parse("a=%ZZ&b=%E2%82&c=1&c=2&=x&&d&e=%+F");
        assert_eq!(q.get("c"), Some("1"));
        assert_eq!(q.get("d"), Some(""));
        assert_eq!(issues.len(), 4, "{issues:?}");
        assert!(q.get("e").is_none(), "a signed escape is not hex");
        let long = format!("q={}", "9".repeat(MAX_VALUE_LEN + 1));
        let (q, issues) = Query::parse(&long);
        assert!(q.is_empty() && issues.len() == 1);
        let huge = "a=1&".repeat(MAX_QUERY_LEN);
        let (q, issues) = Query::parse(&huge);
        assert!(q.is_empty());
        assert!(issues[0].reason.contains("bytes long"), "{issues:?}");
        let many = (0..MAX_PARAMS + 10)
            .map(|i| format!("k{i}=1"))
            .collect::<Vec<_>>()
            .join("&");
        let (q, issues) = Query::parse(&many);
        assert_eq!(q.pairs().len(), MAX_PARAMS);
        assert_eq!(issues.len(), 1);
    }

    #[test]
    fn numbers_and_lists() {
        assert_eq!(parse_number("1.5", 0.0..=2.0), Ok(1.5));
        assert!(parse_number("NaN", 0.0..=2.0).is_err());
        assert!(parse_number("inf", f64::NEG_INFINITY..=f64::INFINITY).is_err());
        assert!(
            parse_number("3", 0.0..=2.0)
                .unwrap_err()
                .contains("outside")
        );
        assert!(
            parse_number("abc", 0.0..=2.0)
                .unwrap_err()
                .contains("not a number")
        );
        assert_eq!(parse_list("1, 2,3", 3, 0.0..=5.0), Ok(vec![1.0, 2.0, 3.0]));
        assert!(
            parse_list("1,2", 3, 0.0..=5.0)
                .unwrap_err()
                .contains("expected 3")
        );
        assert!(
            parse_list("1,x,3", 3, 0.0..=5.0)
                .unwrap_err()
                .contains("entry 2")
        );
        assert!(parse_list(&"1,".repeat(100), 3, 0.0..=5.0).is_err());
    }

    #[test]
    fn choices_and_angles() {
        let (q, _) = Query::parse("a=%20x%20&b=y&deg=90,-45");
        let mut issues = Vec::new();
        assert_eq!(
            read_choice(&q, "a", &[("x", 1), ("z", 2)], &mut issues),
            Some(1)
        );
        assert_eq!(
            read_choice(&q, "b", &[("x", 1), ("z", 2)], &mut issues),
            None
        );
        assert_eq!(read_choice(&q, "missing", &[("x", 1)], &mut issues), None);
        assert_eq!(issues.len(), 1, "{issues:?}");
        assert_eq!(issues[0].reason, "must be x or z");
        assert_eq!(choice_reason(["a", "b", "c"]), "must be a, b or c");
        assert_eq!(
            choice_reason(["a", "b", "c", "d", "e"]),
            "must be one of a, b, c, d, e"
        );
        let rad = read_angles_deg(&q, "deg", 2, -180.0..=180.0, "angles", &mut issues).unwrap();
        assert_eq!(angles_to_param(&rad, 4), "90,-45");
        assert!(read_angles_deg(&q, "deg", 3, -180.0..=180.0, "angles", &mut issues).is_none());
        assert!(
            issues[1].reason.starts_with("angles: expected 3"),
            "{issues:?}"
        );
    }

    #[test]
    fn issue_text_names_parameter_and_reason() {
        let i = ParamIssue::new("q", "abc", "it is not a number");
        assert_eq!(i.to_string(), "`q=abc` was ignored: it is not a number");
        let long = ParamIssue::new("q", &"x".repeat(100), "too long");
        assert!(long.value.chars().count() <= 41);
    }
}
