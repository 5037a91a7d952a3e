//! Native rbot: `rbot [QUERY]`, e.g. `rbot "lesson=manipulability_planar&robot=3r&q=0,90,0"`.
//!
//! The query has the same form as the web app's URL query; the window title shows the query of the
//! current view, so a view can be reproduced from the terminal as on the web.

#![cfg_attr(target_arch = "wasm32", allow(unused))]

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    let query = std::env::args().nth(1).unwrap_or_default();
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("rbot")
            .with_inner_size([1200.0, 800.0])
            .with_min_inner_size([480.0, 360.0]),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "rbot",
        options,
        Box::new(move |cc| {
            if let Some(render_state) = cc.wgpu_render_state.as_ref() {
                rbot_scene::view3d::install(render_state);
            }
            let ctx = cc.egui_ctx.clone();
            let app = rbot_app::RbotApp::new(
                &cc.egui_ctx,
                rbot_app::AppOptions {
                    query,
                    on_query_change: Some(Box::new(move |q| {
                        let title = if q.is_empty() {
                            "rbot".to_owned()
                        } else {
                            format!("rbot — ?{q}")
                        };
                        ctx.send_viewport_cmd(egui::ViewportCommand::Title(title));
                    })),
                    ..Default::default()
                },
            );
            Ok(Box::new(app))
        }),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    // The web build starts from `WebHandle::start` (see web.rs); this binary is native only.
}
