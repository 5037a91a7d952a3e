//! Widget inspection for browser tests: the AccessKit tree egui builds each frame, flattened to JSON.
//!
//! Browser end-to-end tests cannot see inside the canvas, so the web handle can turn on egui's
//! AccessKit output ([`crate::web::WebHandle::enable_inspection`]) and read, for every widget on
//! screen, its role, label, value and bounds in CSS pixels relative to the canvas. The tests then find
//! a slider by its label exactly as the native `egui_kittest` tests do, and drag it with the mouse.

use std::fmt::Write as _;
use std::sync::Arc;

use egui::accesskit::{self, NodeId, TreeUpdate};
use egui::mutex::Mutex;

/// The egui plugin that keeps the latest widget list.
pub struct Inspector {
    /// The latest list, as a JSON array.
    pub json: Arc<Mutex<String>>,
}

impl egui::Plugin for Inspector {
    fn debug_name(&self) -> &'static str {
        "rbot_inspector"
    }

    fn output_hook(&mut self, _ctx: &egui::Context, output: &mut egui::FullOutput) {
        if let Some(update) = &output.platform_output.accesskit_update {
            *self.json.lock() = widgets_json(update);
        }
    }
}

/// Flattens a tree update to `[{"role":…,"label":…,"value":…,"numeric":…,"x":…,"y":…,"w":…,"h":…}, …]`.
/// A node without its own label takes the text of the nodes it is labelled by.
fn widgets_json(update: &TreeUpdate) -> String {
    let by_id: std::collections::HashMap<NodeId, &accesskit::Node> =
        update.nodes.iter().map(|(id, node)| (*id, node)).collect();
    let text_of = |node: &accesskit::Node| -> Option<String> {
        node.label().or_else(|| node.value()).map(str::to_owned)
    };
    let mut out = String::from("[");
    let mut first = true;
    for (_, node) in &update.nodes {
        let Some(bounds) = node.bounds() else {
            continue;
        };
        let label = node.label().map(str::to_owned).or_else(|| {
            let names: Vec<String> = node
                .labelled_by()
                .iter()
                .filter_map(|id| by_id.get(id).and_then(|n| text_of(n)))
                .collect();
            (!names.is_empty()).then(|| names.join(" "))
        });
        if !first {
            out.push(',');
        }
        first = false;
        write!(
            out,
            "{{\"role\":{},\"label\":{},\"value\":{},\"numeric\":{},\"x\":{},\"y\":{},\"w\":{},\"h\":{}}}",
            json_string(&format!("{:?}", node.role())),
            label.as_deref().map_or_else(|| "null".to_owned(), json_string),
            node.value().map_or_else(|| "null".to_owned(), json_string),
            node.numeric_value().filter(|v| v.is_finite()).map_or_else(|| "null".to_owned(), |v| v.to_string()),
            bounds.x0,
            bounds.y0,
            bounds.x1 - bounds.x0,
            bounds.y1 - bounds.y0,
        )
        .ok();
    }
    out.push(']');
    out
}

fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => {
                write!(out, "\\u{:04x}", c as u32).ok();
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
