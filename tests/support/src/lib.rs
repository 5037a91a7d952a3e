//! Shared set-up of rbot's `egui_kittest` tests.
//!
//! Snapshots are rendered by wgpu on Mesa's **lavapipe** (the Vulkan software rasterizer, package
//! `mesa-vulkan-drivers`), never on a hardware GPU and never on OSMesa, so that the PNGs are the same
//! on every machine. [`lavapipe_setup`] refuses any other adapter with a message saying what to install.
//! Sizes, pixels-per-point and theme are fixed here so that every snapshot is taken the same way.
//!
//! ## Conventions
//! - Every harness is built with [`harness_builder`]: lavapipe, 1 pixel per point, the dark theme,
//!   rbot's fonts, the 3D renderer installed; sizes are [`WIDE`] (the app, wide lessons) or [`NARROW`]
//!   (embedded widgets).
//! - Pointer drags are real events ([`drag`]): press, several moves, release — as egui needs to see a
//!   drag and as a student makes one.
//!
//! ## Contents
//! [`is_lavapipe`], [`lavapipe_setup`] and [`lavapipe_renderer`] (the adapter rule), [`harness_builder`],
//! [`drag`], [`WIDE`], [`NARROW`].

use std::sync::{Arc, OnceLock};

use egui_kittest::{Harness, HarnessBuilder};
use egui_wgpu::wgpu;

/// The window size of full-app and wide-lesson snapshots, in points.
pub const WIDE: egui::Vec2 = egui::vec2(1100.0, 760.0);
/// The size of narrow (embedded-widget) snapshots, in points.
pub const NARROW: egui::Vec2 = egui::vec2(520.0, 1000.0);

/// `true` if an adapter is lavapipe: Vulkan, a CPU device, Mesa's `llvmpipe` rasterizer.
pub fn is_lavapipe(info: &wgpu::AdapterInfo) -> bool {
    info.backend == wgpu::Backend::Vulkan
        && info.device_type == wgpu::DeviceType::Cpu
        && info.name.to_ascii_lowercase().contains("llvmpipe")
}

/// A wgpu set-up that only accepts lavapipe.
pub fn lavapipe_setup() -> egui_wgpu::WgpuSetup {
    let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    setup.instance_descriptor.backends = wgpu::Backends::VULKAN;
    setup.native_adapter_selector = Some(Arc::new(|adapters, _surface| {
        adapters
            .iter()
            .find(|a| is_lavapipe(&a.get_info()))
            .cloned()
            .ok_or_else(|| {
                let seen: Vec<String> = adapters
                    .iter()
                    .map(|a| {
                        let i = a.get_info();
                        format!("{} ({:?}, {:?})", i.name, i.backend, i.device_type)
                    })
                    .collect();
                format!(
                    "no lavapipe adapter (Vulkan on llvmpipe) found; install the Debian package \
                     mesa-vulkan-drivers. Adapters seen: {seen:?}"
                )
            })
    }));
    egui_wgpu::WgpuSetup::CreateNew(setup)
}

/// The one lavapipe device of a test binary, created on first use. Creating a Vulkan instance,
/// adapter and device costs about 65 ms, and most harnesses are built to read AccessKit values, not
/// to render; sharing one device (wgpu's device and queue are thread-safe) makes a harness cost what
/// its own egui renderer costs. Every harness still gets its own renderer, so textures never mix.
fn shared_lavapipe() -> &'static egui_wgpu::WgpuSetupExisting {
    static DEVICE: OnceLock<egui_wgpu::WgpuSetupExisting> = OnceLock::new();
    DEVICE.get_or_init(|| {
        let first = egui_kittest::wgpu::create_render_state(
            lavapipe_setup(),
            egui_wgpu::RendererOptions::PREDICTABLE,
        );
        egui_wgpu::WgpuSetupExisting {
            instance: first.instance,
            adapter: first.adapter,
            device: first.device,
            queue: first.queue,
        }
    })
}

/// A wgpu renderer for snapshots: lavapipe (the binary's shared device), egui's predictable
/// settings, and rbot's 3D viewport installed (as the app does at start-up).
pub fn lavapipe_renderer() -> egui_kittest::wgpu::WgpuTestRenderer {
    let shared = shared_lavapipe();
    let setup = egui_wgpu::WgpuSetup::Existing(egui_wgpu::WgpuSetupExisting {
        instance: shared.instance.clone(),
        adapter: shared.adapter.clone(),
        device: shared.device.clone(),
        queue: shared.queue.clone(),
    });
    let render_state =
        egui_kittest::wgpu::create_render_state(setup, egui_wgpu::RendererOptions::PREDICTABLE);
    rbot_scene::view3d::install(&render_state);
    egui_kittest::wgpu::WgpuTestRenderer::from_render_state(render_state)
}

/// A harness builder with rbot's fixed snapshot settings: `size` points, 1 pixel per point, dark
/// theme, rbot's fonts, rendered by lavapipe with the 3D viewport installed.
pub fn harness_builder<State>(size: egui::Vec2) -> HarnessBuilder<State> {
    Harness::<State>::builder()
        .with_size(size)
        .with_pixels_per_point(1.0)
        .with_theme(egui::Theme::Dark)
        .with_context_setup(rbot_scene::fonts::install)
        .renderer(lavapipe_renderer())
}

/// Drags the primary pointer button from `from` to `to` with real pointer events: hover, press, six
/// intermediate moves (egui reports a drag only after a few points of movement), release.
pub fn drag<State>(h: &mut Harness<'_, State>, from: egui::Pos2, to: egui::Pos2) {
    h.hover_at(from);
    h.run();
    h.event(egui::Event::PointerButton {
        pos: from,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
    for k in 1..=6_u8 {
        let t = f32::from(k) / 6.0;
        h.hover_at(from + (to - from) * t);
        h.run();
    }
    h.event(egui::Event::PointerButton {
        pos: to,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
}
