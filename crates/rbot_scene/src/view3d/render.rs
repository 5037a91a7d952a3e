//! The wgpu side of the 3D viewport.
//!
//! Each view renders into its own offscreen targets — a multisampled colour and depth buffer resolved
//! into a single-sample image — during egui-wgpu's `prepare` step, then `paint` copies that image into
//! egui's render pass with one full-viewport triangle. Owning the targets keeps the 3D rendering
//! independent of how egui's own pass is configured (egui needs neither depth nor MSAA), and it is the
//! same on Vulkan (lavapipe in the snapshot tests), WebGL2 and WebGPU.
//!
//! Colours are lit in linear space and stored gamma-encoded and premultiplied, the way egui stores
//! its own colours, so the copy into a gamma-space target is exact.

use std::collections::HashMap;

use egui_wgpu::wgpu;
use glam::{Mat3, Mat4, Vec3};
use wgpu::util::DeviceExt as _;

use super::mesh::{Mesh, MeshVertex};
use super::scene::{MeshInstance, Primitive, Scene3d};

/// Format of the offscreen colour targets.
const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Format of the offscreen depth buffer.
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Preferred multisampling; 1 where the adapter cannot do it.
const PREFERRED_SAMPLES: u32 = 4;
/// How many views keep their GPU targets alive at once (least recently drawn is dropped).
const MAX_CACHED_VIEWS: usize = 8;
/// A view not drawn during this many paint-callback preparations (of any view) loses its targets.
const STALE_AFTER_PREPARES: u64 = 32;

const INSTANCE_FLOATS: usize = 32;
const LINE_FLOATS: usize = 12;
const CAMERA_FLOATS: usize = 28;

/// Everything shared by all views, stored in egui-wgpu's callback resources by [`install`].
pub(crate) struct Shared {
    samples: u32,
    mesh_opaque: wgpu::RenderPipeline,
    mesh_transparent: wgpu::RenderPipeline,
    line: wgpu::RenderPipeline,
    blit: wgpu::RenderPipeline,
    camera_layout: wgpu::BindGroupLayout,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    /// Vertex buffer, index buffer and index count per [`Primitive`].
    meshes: Vec<(wgpu::Buffer, wgpu::Buffer, u32)>,
    views: HashMap<egui::Id, ViewTargets>,
    clock: u64,
    max_texture: u32,
}

struct ViewTargets {
    size: [u32; 2],
    color_msaa: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
    blit_group: wgpu::BindGroup,
    blit_uniform: wgpu::Buffer,
    camera_uniform: wgpu::Buffer,
    camera_group: wgpu::BindGroup,
    instances: Option<(wgpu::Buffer, u64)>,
    lines: Option<(wgpu::Buffer, u64)>,
    last_used: u64,
    resolved: wgpu::TextureView,
}

/// Registers the 3D renderer with an egui-wgpu render state whose egui pass has no depth buffer and
/// no multisampling (eframe's and egui_kittest's defaults). Call once, at start-up; without it a
/// [`super::Viewport3d`] shows only its background and a note.
pub fn install(render_state: &egui_wgpu::RenderState) {
    install_for_pass(render_state, 1, None);
}

/// As [`install`], for an egui pass with `egui_msaa_samples` samples and an optional depth buffer.
pub fn install_for_pass(
    render_state: &egui_wgpu::RenderState,
    egui_msaa_samples: u32,
    egui_depth_format: Option<wgpu::TextureFormat>,
) {
    let device = &render_state.device;
    let supports = |format: wgpu::TextureFormat| {
        render_state
            .adapter
            .get_texture_format_features(format)
            .flags
            .sample_count_supported(PREFERRED_SAMPLES)
    };
    let samples = if supports(COLOR_FORMAT) && supports(DEPTH_FORMAT) {
        PREFERRED_SAMPLES
    } else {
        1
    };
    let shared = Shared::new(
        device,
        render_state.target_format,
        samples,
        egui_msaa_samples.max(1),
        egui_depth_format,
    );
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(shared);
}

fn uniform_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

const fn attr(location: u32, offset: u64, format: wgpu::VertexFormat) -> wgpu::VertexAttribute {
    wgpu::VertexAttribute {
        format,
        offset,
        shader_location: location,
    }
}

const MESH_VERTEX_ATTRS: [wgpu::VertexAttribute; 2] = [
    attr(0, 0, wgpu::VertexFormat::Float32x3),
    attr(1, 12, wgpu::VertexFormat::Float32x3),
];
const MESH_INSTANCE_ATTRS: [wgpu::VertexAttribute; 8] = [
    attr(2, 0, wgpu::VertexFormat::Float32x4),
    attr(3, 16, wgpu::VertexFormat::Float32x4),
    attr(4, 32, wgpu::VertexFormat::Float32x4),
    attr(5, 48, wgpu::VertexFormat::Float32x4),
    attr(6, 64, wgpu::VertexFormat::Float32x4),
    attr(7, 80, wgpu::VertexFormat::Float32x4),
    attr(8, 96, wgpu::VertexFormat::Float32x4),
    attr(9, 112, wgpu::VertexFormat::Float32x4),
];
const LINE_ATTRS: [wgpu::VertexAttribute; 3] = [
    attr(0, 0, wgpu::VertexFormat::Float32x4),
    attr(1, 16, wgpu::VertexFormat::Float32x4),
    attr(2, 32, wgpu::VertexFormat::Float32x4),
];

fn bytes_len(floats: usize) -> u64 {
    u64::try_from(floats * 4).unwrap_or(u64::MAX)
}

impl Shared {
    #[expect(
        clippy::too_many_lines,
        reason = "one descriptor per pipeline, read top to bottom"
    )]
    fn new(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        samples: u32,
        egui_samples: u32,
        egui_depth: Option<wgpu::TextureFormat>,
    ) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("rbot_view3d"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shader.wgsl").into()),
        });
        let camera_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("rbot_view3d_camera"),
            entries: &[uniform_entry(
                0,
                wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
            )],
        });
        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("rbot_view3d_blit"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
                uniform_entry(2, wgpu::ShaderStages::FRAGMENT),
            ],
        });
        let scene_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("rbot_view3d_scene"),
            bind_group_layouts: &[Some(&camera_layout)],
            immediate_size: 0,
        });
        let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("rbot_view3d_blit"),
            bind_group_layouts: &[Some(&blit_layout)],
            immediate_size: 0,
        });
        let premultiplied = Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING);
        let depth = |write: bool| {
            Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(write),
                depth_compare: Some(wgpu::CompareFunction::LessEqual),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            })
        };
        let multisample = wgpu::MultisampleState {
            count: samples,
            mask: !0,
            alpha_to_coverage_enabled: false,
        };
        let mesh_buffers = [
            wgpu::VertexBufferLayout {
                array_stride: 24,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &MESH_VERTEX_ATTRS,
            },
            wgpu::VertexBufferLayout {
                array_stride: bytes_len(INSTANCE_FLOATS),
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &MESH_INSTANCE_ATTRS,
            },
        ];
        let mesh_pipeline = |label: &str, blend, write: bool, cull: Option<wgpu::Face>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&scene_layout),
                vertex: wgpu::VertexState {
                    module: &shader,
                    entry_point: Some("vs_mesh"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &[Some(mesh_buffers[0].clone()), Some(mesh_buffers[1].clone())],
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    front_face: wgpu::FrontFace::Ccw,
                    cull_mode: cull,
                    ..wgpu::PrimitiveState::default()
                },
                depth_stencil: depth(write),
                multisample,
                fragment: Some(wgpu::FragmentState {
                    module: &shader,
                    entry_point: Some("fs_mesh"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: COLOR_FORMAT,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        // Opaque meshes are drawn double-sided (flattened ellipsoids and open ends must not vanish);
        // translucent ones cull back faces so each surface blends once.
        let mesh_opaque = mesh_pipeline("rbot_view3d_mesh_opaque", None, true, None);
        let mesh_transparent = mesh_pipeline(
            "rbot_view3d_mesh_transparent",
            premultiplied,
            false,
            Some(wgpu::Face::Back),
        );
        let line = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("rbot_view3d_line"),
            layout: Some(&scene_layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_line"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: bytes_len(LINE_FLOATS),
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: &LINE_ATTRS,
                })],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: depth(false),
            multisample,
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_line"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: COLOR_FORMAT,
                    blend: premultiplied,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let blit = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("rbot_view3d_blit"),
            layout: Some(&blit_pipeline_layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_blit"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: egui_depth.map(|format| wgpu::DepthStencilState {
                format,
                depth_write_enabled: Some(false),
                depth_compare: Some(wgpu::CompareFunction::Always),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            }),
            multisample: wgpu::MultisampleState {
                count: egui_samples,
                mask: !0,
                alpha_to_coverage_enabled: false,
            },
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some(if target_format.is_srgb() {
                    "fs_blit_srgb"
                } else {
                    "fs_blit"
                }),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target_format,
                    blend: premultiplied,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("rbot_view3d_blit"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..wgpu::SamplerDescriptor::default()
        });
        let meshes = Primitive::ALL
            .iter()
            .map(|p| {
                let mesh = match p {
                    Primitive::Cube => Mesh::cube(),
                    Primitive::Cylinder => Mesh::cylinder(),
                    Primitive::Cone => Mesh::cone(),
                    Primitive::Sphere => Mesh::sphere(),
                };
                let vertices: Vec<f32> = mesh
                    .vertices
                    .iter()
                    .flat_map(|v: &MeshVertex| v.position.into_iter().chain(v.normal))
                    .collect();
                let vb = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some("rbot_view3d_mesh_vertices"),
                    contents: bytemuck::cast_slice(&vertices),
                    usage: wgpu::BufferUsages::VERTEX,
                });
                let ib = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some("rbot_view3d_mesh_indices"),
                    contents: bytemuck::cast_slice(&mesh.indices),
                    usage: wgpu::BufferUsages::INDEX,
                });
                (ib_count(&mesh), vb, ib)
            })
            .map(|(n, vb, ib)| (vb, ib, n))
            .collect();
        Self {
            samples,
            mesh_opaque,
            mesh_transparent,
            line,
            blit,
            camera_layout,
            blit_layout,
            sampler,
            meshes,
            views: HashMap::new(),
            clock: 0,
            max_texture: device.limits().max_texture_dimension_2d,
        }
    }

    /// Makes sure the view `id` has targets of `size` pixels (clamped to the device limit).
    fn targets(&mut self, device: &wgpu::Device, id: egui::Id, size: [u32; 2]) {
        self.clock += 1;
        let size = [
            size[0].clamp(1, self.max_texture),
            size[1].clamp(1, self.max_texture),
        ];
        let stale = self.views.get(&id).is_none_or(|v| v.size != size);
        if stale {
            if !self.views.contains_key(&id)
                && self.views.len() >= MAX_CACHED_VIEWS
                && let Some(oldest) = self
                    .views
                    .iter()
                    .min_by_key(|(_, v)| v.last_used)
                    .map(|(k, _)| *k)
            {
                self.views.remove(&oldest);
            }
            let old = self.views.remove(&id);
            let targets = self.create_targets(device, size, old);
            self.views.insert(id, targets);
        }
        let clock = self.clock;
        if let Some(view) = self.views.get_mut(&id) {
            view.last_used = clock;
        }
        // Free the targets of views that stopped drawing (a lesson left, a view scrolled away): a
        // view at 4× MSAA on a high-density screen holds tens of megabytes of GPU memory.
        self.views
            .retain(|k, v| *k == id || clock - v.last_used <= STALE_AFTER_PREPARES);
    }

    fn create_targets(
        &self,
        device: &wgpu::Device,
        size: [u32; 2],
        old: Option<ViewTargets>,
    ) -> ViewTargets {
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let texture = |label: &str, format, samples, usage| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let target = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let resolved = texture(
            "rbot_view3d_image",
            COLOR_FORMAT,
            1,
            target | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let color_msaa = (self.samples > 1)
            .then(|| texture("rbot_view3d_msaa", COLOR_FORMAT, self.samples, target));
        let depth = texture("rbot_view3d_depth", DEPTH_FORMAT, self.samples, target);
        let (camera_uniform, blit_uniform, instances, lines) = match old {
            Some(o) => (o.camera_uniform, o.blit_uniform, o.instances, o.lines),
            None => (
                device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("rbot_view3d_camera"),
                    size: bytes_len(CAMERA_FLOATS),
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                }),
                device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("rbot_view3d_blit"),
                    size: 16,
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                }),
                None,
                None,
            ),
        };
        let camera_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("rbot_view3d_camera"),
            layout: &self.camera_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: camera_uniform.as_entire_binding(),
            }],
        });
        let blit_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("rbot_view3d_blit"),
            layout: &self.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&resolved),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: blit_uniform.as_entire_binding(),
                },
            ],
        });
        ViewTargets {
            size,
            color_msaa,
            depth,
            blit_group,
            blit_uniform,
            camera_uniform,
            camera_group,
            instances,
            lines,
            last_used: 0,
            resolved,
        }
    }
}

fn ib_count(mesh: &Mesh) -> u32 {
    u32::try_from(mesh.indices.len()).unwrap_or(u32::MAX)
}

/// Writes `data` into `slot`, growing the buffer (to a power of two) when it is too small.
fn upload(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    slot: &mut Option<(wgpu::Buffer, u64)>,
    data: &[f32],
    label: &str,
) {
    let needed = bytes_len(data.len()).max(16);
    let big_enough = slot.as_ref().is_some_and(|(_, cap)| *cap >= needed);
    if !big_enough {
        let cap = needed.next_power_of_two();
        *slot = Some((
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: cap,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
            cap,
        ));
    }
    if let Some((buffer, _)) = slot
        && !data.is_empty()
    {
        queue.write_buffer(buffer, 0, bytemuck::cast_slice(data));
    }
}

/// One draw call: a primitive's mesh for a contiguous range of instances.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Batch {
    primitive: usize,
    first: u32,
    count: u32,
    transparent: bool,
}

/// The GPU-ready content of one view for one frame, built on the UI thread.
pub(crate) struct Frame {
    /// The view's egui id (its offscreen targets are cached under it).
    pub id: egui::Id,
    /// Size of the view in physical pixels.
    pub size_px: [u32; 2],
    /// Top-left corner of the view in the target, physical pixels.
    pub origin_px: [f32; 2],
    /// Pixels per point (line widths are in points).
    pub pixels_per_point: f32,
    /// Camera uniform: `clip_from_world` (16), eye (4), light (4), viewport (4).
    pub camera: [f32; CAMERA_FLOATS],
    /// Background, gamma-encoded premultiplied (as stored in the image).
    pub clear: wgpu::Color,
    /// Instances, batches and lines.
    pub content: Content,
}

/// Instance data sorted into draw calls.
pub(crate) struct Content {
    instances: Vec<f32>,
    batches: Vec<Batch>,
    lines: Vec<f32>,
    line_count: u32,
}

/// The camera uniform for `clip_from_world`, the eye position, a key light above and behind the
/// eye's right shoulder, and the view size in pixels with the pixels per point.
pub(crate) fn camera_uniform(
    clip_from_world: Mat4,
    eye: Vec3,
    light: Vec3,
    size_px: [f32; 2],
    pixels_per_point: f32,
) -> [f32; CAMERA_FLOATS] {
    let mut u = [0.0; CAMERA_FLOATS];
    u[..16].copy_from_slice(&clip_from_world.to_cols_array());
    u[16..19].copy_from_slice(&eye.to_array());
    u[20..23].copy_from_slice(&light.normalize_or(Vec3::Z).to_array());
    u[24] = size_px[0];
    u[25] = size_px[1];
    u[26] = pixels_per_point;
    u
}

/// `c` as gamma-encoded premultiplied floats for a clear colour.
pub(crate) fn clear_color(c: egui::Color32) -> wgpu::Color {
    let [r, g, b, a] = c.to_array();
    let unit = |v: u8| f64::from(v) / 255.0;
    wgpu::Color {
        r: unit(r),
        g: unit(g),
        b: unit(b),
        a: unit(a),
    }
}

fn linear(c: egui::Color32) -> [f32; 4] {
    // Color32 is premultiplied sRGB; the shader wants straight linear RGB and alpha.
    let rgba = egui::Rgba::from(c);
    let a = rgba.a();
    if a <= 0.0 {
        return [0.0; 4];
    }
    [rgba.r() / a, rgba.g() / a, rgba.b() / a, a]
}

fn instance_floats(inst: &MeshInstance, color: egui::Color32, out: &mut Vec<f32>) {
    out.extend_from_slice(&inst.model.to_cols_array());
    // Cofactor matrix of the linear part: det(A)·A⁻ᵀ, defined even when A is singular; the shader
    // normalises, so the scale factor does not matter.
    let a = Mat3::from_mat4(inst.model);
    let (c0, c1, c2) = (a.x_axis, a.y_axis, a.z_axis);
    let cof = Mat3::from_cols(c1.cross(c2), c2.cross(c0), c0.cross(c1));
    let cof = if a.determinant() < 0.0 { -cof } else { cof };
    for col in [cof.x_axis, cof.y_axis, cof.z_axis] {
        out.extend_from_slice(&[col.x, col.y, col.z, 0.0]);
    }
    out.extend_from_slice(&linear(color));
}

impl Content {
    /// Sorts the scene into draw batches: opaque meshes grouped by primitive, then translucent ones
    /// from back to front as seen from `eye`; `highlight` brightens the meshes of one pickable.
    pub fn new(scene: &Scene3d, eye: Vec3, highlight: Option<super::scene::PickId>) -> Self {
        let color_of = |m: &MeshInstance| {
            if highlight.is_some() && m.pick == highlight {
                m.color.lerp_to_gamma(egui::Color32::WHITE, 0.35)
            } else {
                m.color
            }
        };
        let mut instances = Vec::with_capacity(scene.meshes.len() * INSTANCE_FLOATS);
        let mut batches = Vec::new();
        let mut first = 0_u32;
        for p in Primitive::ALL {
            let mut count = 0_u32;
            for m in scene
                .meshes
                .iter()
                .filter(|m| m.primitive == p && m.color.a() == 255)
            {
                instance_floats(m, color_of(m), &mut instances);
                count += 1;
            }
            if count > 0 {
                batches.push(Batch {
                    primitive: p.index(),
                    first,
                    count,
                    transparent: false,
                });
                first += count;
            }
        }
        let mut translucent: Vec<(&MeshInstance, f32)> = scene
            .meshes
            .iter()
            .filter(|m| m.color.a() < 255 && m.color.a() > 0)
            .map(|m| (m, (m.model.w_axis.truncate() - eye).length_squared()))
            .collect();
        translucent.sort_by(|a, b| b.1.total_cmp(&a.1));
        for (m, _) in translucent {
            instance_floats(m, color_of(m), &mut instances);
            match batches.last_mut() {
                Some(b) if b.transparent && b.primitive == m.primitive.index() => b.count += 1,
                _ => batches.push(Batch {
                    primitive: m.primitive.index(),
                    first,
                    count: 1,
                    transparent: true,
                }),
            }
            first += 1;
        }
        let mut lines = Vec::with_capacity(scene.lines.len() * LINE_FLOATS);
        for l in &scene.lines {
            lines.extend_from_slice(&[l.a.x, l.a.y, l.a.z, l.width, l.b.x, l.b.y, l.b.z, 0.0]);
            lines.extend_from_slice(&linear(l.color));
        }
        let line_count = u32::try_from(scene.lines.len()).unwrap_or(u32::MAX);
        Self {
            instances,
            batches,
            lines,
            line_count,
        }
    }
}

/// Records the view's render pass: opaque meshes, then lines, then translucent meshes back to front.
fn encode(shared: &Shared, view: &ViewTargets, frame: &Frame, encoder: &mut wgpu::CommandEncoder) {
    let samples = shared.samples;
    let (color_view, resolve) = match &view.color_msaa {
        Some(msaa) => (msaa, Some(&view.resolved)),
        None => (&view.resolved, None),
    };
    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("rbot_view3d"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: color_view,
            depth_slice: None,
            resolve_target: resolve,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(frame.clear),
                store: if samples > 1 {
                    wgpu::StoreOp::Discard
                } else {
                    wgpu::StoreOp::Store
                },
            },
        })],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view: &view.depth,
            depth_ops: Some(wgpu::Operations {
                load: wgpu::LoadOp::Clear(1.0),
                store: wgpu::StoreOp::Discard,
            }),
            stencil_ops: None,
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    pass.set_bind_group(0, &view.camera_group, &[]);
    let draw_batches = |pass: &mut wgpu::RenderPass<'_>, transparent: bool| {
        let Some((instances, _)) = &view.instances else {
            return;
        };
        pass.set_pipeline(if transparent {
            &shared.mesh_transparent
        } else {
            &shared.mesh_opaque
        });
        pass.set_vertex_buffer(1, instances.slice(..));
        for b in frame
            .content
            .batches
            .iter()
            .filter(|b| b.transparent == transparent)
        {
            let (vb, ib, n) = &shared.meshes[b.primitive];
            pass.set_vertex_buffer(0, vb.slice(..));
            pass.set_index_buffer(ib.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..*n, 0, b.first..b.first + b.count);
        }
    };
    draw_batches(&mut pass, false);
    if frame.content.line_count > 0
        && let Some((lines, _)) = &view.lines
    {
        pass.set_pipeline(&shared.line);
        pass.set_vertex_buffer(0, lines.slice(..));
        pass.draw(0..6, 0..frame.content.line_count);
    }
    draw_batches(&mut pass, true);
}

/// The paint callback of one view.
pub(crate) struct ViewCallback(pub Frame);

impl egui_wgpu::CallbackTrait for ViewCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let frame = &self.0;
        let Some(shared) = resources.get_mut::<Shared>() else {
            return Vec::new();
        };
        if frame.size_px[0] == 0 || frame.size_px[1] == 0 {
            return Vec::new();
        }
        shared.targets(device, frame.id, frame.size_px);
        let Some(view) = shared.views.get_mut(&frame.id) else {
            return Vec::new();
        };
        let mut camera = frame.camera;
        // The shader works in the offscreen image's pixels (which may be clamped smaller).
        #[expect(
            clippy::cast_precision_loss,
            reason = "texture sizes are far below 2²⁴"
        )]
        {
            camera[24] = view.size[0] as f32;
            camera[25] = view.size[1] as f32;
            camera[26] = frame.pixels_per_point * view.size[0] as f32 / frame.size_px[0] as f32;
        }
        queue.write_buffer(&view.camera_uniform, 0, bytemuck::cast_slice(&camera));
        #[expect(
            clippy::cast_precision_loss,
            reason = "texture sizes are far below 2²⁴"
        )]
        let blit = [
            frame.origin_px[0],
            frame.origin_px[1],
            frame.size_px[0] as f32,
            frame.size_px[1] as f32,
        ];
        queue.write_buffer(&view.blit_uniform, 0, bytemuck::cast_slice(&blit));
        upload(
            device,
            queue,
            &mut view.instances,
            &frame.content.instances,
            "rbot_view3d_instances",
        );
        upload(
            device,
            queue,
            &mut view.lines,
            &frame.content.lines,
            "rbot_view3d_lines",
        );
        let shared = &*shared;
        if let Some(view) = shared.views.get(&frame.id) {
            encode(shared, view, frame, encoder);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(shared) = resources.get::<Shared>() else {
            return;
        };
        let Some(view) = shared.views.get(&self.0.id) else {
            return;
        };
        render_pass.set_pipeline(&shared.blit);
        render_pass.set_bind_group(0, &view.blit_group, &[]);
        render_pass.draw(0..3, 0..1);
    }
}
