//! The URL state: `to_query` / `apply_query` of the lesson as `query_pairs` / `read_query`, and the
//! frames' parameter `f=` written and read.

use rbot_core::rotation::Axis;

use super::checker::{matrix_text_from_param, matrix_text_to_param};
use super::model::frame_name;
use super::{ANGLE_RANGE_DEG, FrameSpec, MAX_FRAMES, OFFSET_LIMIT, POINT_LIMIT};
use crate::Lesson;
use crate::space;
use crate::url_state::{
    MAX_VALUE_LEN, ParamIssue, Query, format_list, format_number, parse_list, parse_number,
    read_flag, read_vec3,
};

impl super::HomogeneousTransforms {
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = Vec::new();
        let frames = frames_to_param(&self.frames);
        if frames != frames_to_param(&d.frames) {
            out.push(("f".to_owned(), frames));
        }
        if self.selected != d.selected {
            out.push(("sel".to_owned(), self.selected.to_string()));
        }
        let pt = format_list(self.point, 4);
        if pt != format_list(d.point, 4) {
            out.push(("pt".to_owned(), pt));
        }
        if self.point_frame != d.point_frame {
            out.push(("in".to_owned(), frame_name(self.point_frame)));
        }
        if self.show_vector {
            out.push(("vec".to_owned(), "1".to_owned()));
        }
        if self.show_reversed {
            out.push(("rev".to_owned(), "1".to_owned()));
        }
        let m = matrix_text_to_param(&self.matrix_text);
        if m != matrix_text_to_param(&d.matrix_text) && m.len() <= MAX_VALUE_LEN {
            out.push(("m".to_owned(), m));
        }
        self.seed.push_param(&mut out);
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &self.home_camera());
        }
        out
    }

    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(v) = query.get("f") {
            match frames_from_param(v) {
                Ok(f) => {
                    self.frames = f;
                    self.selected = self.selected.min(self.frames.len());
                    self.point_frame = self.point_frame.min(self.frames.len());
                }
                Err(e) => issues.push(ParamIssue::new("f", v, format!("frames: {e}"))),
            }
        }
        let n = self.frames.len();
        if let Some(v) = query.get("sel") {
            match v.trim().parse::<usize>() {
                Ok(k) if (1..=n).contains(&k) => self.selected = k,
                _ => issues.push(ParamIssue::new(
                    "sel",
                    v,
                    format!("the selected frame must be a number from 1 to {n}"),
                )),
            }
        }
        read_vec3(
            query,
            "pt",
            -POINT_LIMIT..=POINT_LIMIT,
            "point x, y, z",
            &mut self.point,
            &mut issues,
        );
        if let Some(v) = query.get("in") {
            let k = if v.trim() == "s" {
                Some(0)
            } else {
                v.trim()
                    .parse::<usize>()
                    .ok()
                    .filter(|k| (1..=n).contains(k))
            };
            match k {
                Some(k) => self.point_frame = k,
                None => issues.push(ParamIssue::new(
                    "in",
                    v,
                    format!("the point's frame must be s or a number from 1 to {n}"),
                )),
            }
        }
        for (key, flag) in [
            ("vec", &mut self.show_vector),
            ("rev", &mut self.show_reversed),
        ] {
            read_flag(query, key, flag, &mut issues);
        }
        if let Some(v) = query.get("m") {
            // Any text is kept (the checker explains what is wrong with it), within the size bound
            // that Query already enforces.
            self.matrix_text = matrix_text_from_param(v);
        }
        self.seed.read_param(query, &mut issues);
        if let Some(c) = space::read_camera(query, &mut issues) {
            self.camera = Some(c);
        }
        issues
    }
}

fn axis_from_name(s: &str) -> Option<Axis> {
    match s.trim().to_ascii_lowercase().as_str() {
        "x" => Some(Axis::X),
        "y" => Some(Axis::Y),
        "z" => Some(Axis::Z),
        _ => None,
    }
}

fn frames_to_param(frames: &[FrameSpec]) -> String {
    frames
        .iter()
        .map(|f| {
            format!(
                "{},{},{}",
                f.axis.name(),
                format_number(f.angle_deg, 4),
                f.p.iter()
                    .map(|x| format_number(*x, 4))
                    .collect::<Vec<_>>()
                    .join(",")
            )
        })
        .collect::<Vec<_>>()
        .join(";")
}

fn frames_from_param(v: &str) -> Result<Vec<FrameSpec>, String> {
    let parts: Vec<&str> = v.split(';').collect();
    if !(1..=MAX_FRAMES).contains(&parts.len()) {
        return Err(format!(
            "expected 1 to {MAX_FRAMES} frames separated by ';', got {}",
            parts.len()
        ));
    }
    parts
        .iter()
        .enumerate()
        .map(|(i, part)| {
            let fields: Vec<&str> = part.split(',').collect();
            if fields.len() != 5 {
                return Err(format!(
                    "frame {}: expected axis,θ,px,py,pz (5 values), got {}",
                    i + 1,
                    fields.len()
                ));
            }
            let axis = axis_from_name(fields[0])
                .ok_or_else(|| format!("frame {}: the axis must be x, y or z", i + 1))?;
            let angle = parse_number(fields[1], ANGLE_RANGE_DEG)
                .map_err(|e| format!("frame {}: angle (degrees): {e}", i + 1))?;
            let p = parse_list(&fields[2..].join(","), 3, -OFFSET_LIMIT..=OFFSET_LIMIT)
                .map_err(|e| format!("frame {}: origin p: {e}", i + 1))?;
            Ok(FrameSpec {
                axis,
                angle_deg: angle,
                p: [p[0], p[1], p[2]],
            })
        })
        .collect()
}
