//! URL routing: the query picks the lesson (`lesson=`), the app's own parameters (`embed=`,
//! `backend=`) and the lesson's; every parameter that cannot be used becomes a [`ParamIssue`] for the
//! banner. The inverse, [`RbotApp::query`], is what the address bar and "Copy link" show.

use rbot_lessons::ParamIssue;
use rbot_lessons::url_state::{Query, encode};

use crate::RbotApp;

/// URL parameters the app itself reads (lessons read the rest).
pub const APP_KEYS: &[&str] = &["lesson", "embed", "backend"];

impl RbotApp {
    /// Routes a URL query: picks the lesson, applies its parameters, and collects every parameter
    /// that was ignored (malformed, out of range, unknown) with the reason.
    pub fn apply_query(&mut self, query: &str) {
        let (query, mut issues) = Query::parse(query);
        self.unknown_lesson = None;
        if let Some(v) = query.get("embed") {
            match v {
                "1" | "true" => self.embed = true,
                "0" | "false" => self.embed = false,
                _ => issues.push(ParamIssue::new("embed", v, "must be 0 or 1")),
            }
        }
        self.backend = match query.get("backend") {
            None => None,
            Some("webgl") => Some("webgl"),
            Some("webgpu") => Some("webgpu"),
            Some(v) => {
                issues.push(ParamIssue::new(
                    "backend",
                    v,
                    "must be webgl or webgpu; WebGL2 is used",
                ));
                None
            }
        };
        self.current = match query.get("lesson") {
            None | Some("") => None,
            Some(id) => {
                let found = self.lessons.iter().position(|l| l.id() == id);
                if found.is_none() {
                    self.unknown_lesson = Some(id.to_owned());
                    issues.push(ParamIssue::new(
                        "lesson",
                        id,
                        "there is no lesson with this id",
                    ));
                }
                found
            }
        };
        let lesson_keys: &[&str] = match self.current {
            Some(i) => {
                let lesson = &mut self.lessons[i];
                issues.extend(lesson.apply_query(&query));
                lesson.query_keys()
            }
            None => &[],
        };
        for (key, value) in query.pairs() {
            if !APP_KEYS.contains(&key.as_str()) && !lesson_keys.contains(&key.as_str()) {
                let reason = if self.current.is_some() {
                    "this lesson has no such parameter"
                } else {
                    "no lesson is open, so lesson parameters do not apply"
                };
                issues.push(ParamIssue::new(key, value, reason));
            }
        }
        self.issues = issues;
    }

    /// The query reproducing what is on screen: `lesson=<id>&<lesson state>` (plus `embed=1` in
    /// embed mode and the `backend` if one was chosen), or empty on the index page.
    pub fn query(&self) -> String {
        let Some(i) = self.current else {
            return self.backend.map_or_else(String::new, |b| {
                encode(&[("backend".to_owned(), b.to_owned())])
            });
        };
        let lesson = &self.lessons[i];
        let mut pairs = vec![("lesson".to_owned(), lesson.id().to_owned())];
        if self.embed {
            pairs.push(("embed".to_owned(), "1".to_owned()));
        }
        if let Some(backend) = self.backend {
            pairs.push(("backend".to_owned(), backend.to_owned()));
        }
        pairs.extend(lesson.to_query());
        encode(&pairs)
    }

    pub(crate) fn open(&mut self, index: Option<usize>) {
        self.show_index_narrow = false;
        if self.current != index {
            self.current = index;
            self.issues.clear();
            self.unknown_lesson = None;
        }
    }

    /// The link the "Copy link" button copies: [`share_link`] of the base URL and [`Self::query`].
    pub fn link(&self) -> String {
        share_link(&self.base_url, &self.query())
    }
}

/// A link to a view: `base?query`, or just `base` for the index page (empty query).
///
/// ```
/// assert_eq!(rbot_app::share_link("https://x/index.html", "lesson=a"), "https://x/index.html?lesson=a");
/// assert_eq!(rbot_app::share_link("index.html", ""), "index.html");
/// ```
pub fn share_link(base_url: &str, query: &str) -> String {
    if query.is_empty() {
        base_url.to_owned()
    } else {
        format!("{base_url}?{query}")
    }
}
