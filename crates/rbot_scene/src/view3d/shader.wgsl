// rbot's 3D viewport: lit instanced meshes, screen-width lines, and the blit into egui's pass.
// Kept to what WebGL2 (GLSL ES 3.0 through naga) can run: uniforms, vertex and instance buffers,
// vertex_index, no storage buffers.

struct Camera {
    clip_from_world: mat4x4<f32>,
    // xyz: eye position (world).
    eye: vec4<f32>,
    // xyz: unit direction towards the key light (world).
    light: vec4<f32>,
    // x, y: target size in pixels; z: pixels per point.
    viewport: vec4<f32>,
};

@group(0) @binding(0) var<uniform> cam: Camera;

fn srgb_from_linear(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(max(c, vec3<f32>(0.0)), vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

fn linear_from_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c / 12.92;
    let hi = pow((max(c, vec3<f32>(0.0)) + 0.055) / 1.055, vec3<f32>(2.4));
    return select(hi, lo, c <= vec3<f32>(0.04045));
}

struct MeshIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // The model matrix, by columns.
    @location(2) m0: vec4<f32>,
    @location(3) m1: vec4<f32>,
    @location(4) m2: vec4<f32>,
    @location(5) m3: vec4<f32>,
    // The normal matrix (cofactor of the model's 3×3 block), by columns.
    @location(6) n0: vec4<f32>,
    @location(7) n1: vec4<f32>,
    @location(8) n2: vec4<f32>,
    // Linear RGB (not premultiplied) and alpha.
    @location(9) color: vec4<f32>,
};

struct MeshOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_mesh(v: MeshIn) -> MeshOut {
    let model = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let world = model * vec4<f32>(v.position, 1.0);
    let normal_matrix = mat3x3<f32>(v.n0.xyz, v.n1.xyz, v.n2.xyz);
    var out: MeshOut;
    out.clip = cam.clip_from_world * world;
    out.world = world.xyz;
    out.normal = normal_matrix * v.normal;
    out.color = v.color;
    return out;
}

@fragment
fn fs_mesh(in: MeshOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let to_eye = normalize(cam.eye.xyz - in.world);
    var n = in.normal;
    let len = length(n);
    // A fully collapsed shape has no normal: light it as if it faced the viewer.
    n = select(to_eye, n / len, len > 1e-12);
    if (!front) {
        n = -n;
    }
    let l = cam.light.xyz;
    let key = max(dot(n, l), 0.0);
    let fill = max(dot(n, to_eye), 0.0);
    let sky = 0.5 + 0.5 * n.z;
    let ambient = mix(0.16, 0.30, sky);
    let h = normalize(l + to_eye);
    let spec = pow(max(dot(n, h), 0.0), 40.0) * 0.22;
    let lit = in.color.rgb * (ambient + 0.58 * key + 0.26 * fill) + vec3<f32>(spec);
    let a = in.color.a;
    return vec4<f32>(srgb_from_linear(min(lit, vec3<f32>(1.0))) * a, a);
}

struct LineIn {
    @builtin(vertex_index) vertex: u32,
    // xyz: start; w: width in points.
    @location(0) a: vec4<f32>,
    // xyz: end.
    @location(1) b: vec4<f32>,
    // Linear RGB and alpha.
    @location(2) color: vec4<f32>,
};

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_line(v: LineIn) -> LineOut {
    var ca = cam.clip_from_world * vec4<f32>(v.a.xyz, 1.0);
    var cb = cam.clip_from_world * vec4<f32>(v.b.xyz, 1.0);
    // Clip the segment against a plane just in front of the eye so both ends project sensibly.
    let near_w = 1e-4;
    if (ca.w < near_w && cb.w >= near_w) {
        ca = mix(ca, cb, (near_w - ca.w) / (cb.w - ca.w));
    } else if (cb.w < near_w && ca.w >= near_w) {
        cb = mix(cb, ca, (near_w - cb.w) / (ca.w - cb.w));
    }
    var out: LineOut;
    out.color = vec4<f32>(srgb_from_linear(v.color.rgb) * v.color.a, v.color.a);
    if (ca.w < near_w && cb.w < near_w) {
        out.clip = vec4<f32>(0.0, 0.0, 2.0, 1.0); // behind the eye: outside the depth range
        return out;
    }
    let px = cam.viewport.xy;
    let sa = ca.xy / ca.w * 0.5 * px;
    let sb = cb.xy / cb.w * 0.5 * px;
    var dir = sb - sa;
    let l = length(dir);
    dir = select(vec2<f32>(1.0, 0.0), dir / l, l > 1e-6);
    let side = vec2<f32>(-dir.y, dir.x);
    let half_width = 0.5 * v.a.w * cam.viewport.z;
    // Two triangles: (a−, a+, b−), (a+, b+, b−); ends extended by half a width (square caps).
    var at_b = false;
    var sign = -1.0;
    switch (v.vertex % 6u) {
        case 0u: { at_b = false; sign = -1.0; }
        case 1u: { at_b = false; sign = 1.0; }
        case 2u: { at_b = true; sign = -1.0; }
        case 3u: { at_b = false; sign = 1.0; }
        case 4u: { at_b = true; sign = 1.0; }
        default: { at_b = true; sign = -1.0; }
    }
    let c = select(ca, cb, at_b);
    let along = select(-dir, dir, at_b);
    let offset_px = (side * sign + along) * half_width;
    let offset_ndc = offset_px / (0.5 * px);
    out.clip = vec4<f32>(c.xy + offset_ndc * c.w, c.z, c.w);
    return out;
}

@fragment
fn fs_line(in: LineOut) -> @location(0) vec4<f32> {
    return in.color;
}

// Blit: copies the resolved offscreen image into egui's render pass.
struct Blit {
    // xy: the view's top-left corner in target pixels; zw: its size in target pixels.
    rect: vec4<f32>,
};

@group(0) @binding(0) var image: texture_2d<f32>;
@group(0) @binding(1) var image_sampler: sampler;
@group(0) @binding(2) var<uniform> blit: Blit;

@vertex
fn vs_blit(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    // One triangle covering the viewport.
    let x = f32(i32(i & 1u) * 4 - 1);
    let y = f32(i32(i >> 1u) * 4 - 1);
    return vec4<f32>(x, y, 0.0, 1.0);
}

fn sample_image(frag: vec4<f32>) -> vec4<f32> {
    let uv = (frag.xy - blit.rect.xy) / blit.rect.zw;
    return textureSampleLevel(image, image_sampler, uv, 0.0);
}

// Into a gamma-space target (egui's usual Rgba8Unorm / Bgra8Unorm).
@fragment
fn fs_blit(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    return sample_image(frag);
}

// Into an sRGB target, which encodes on write: hand it linear values.
@fragment
fn fs_blit_srgb(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let c = sample_image(frag);
    let a = max(c.a, 1e-6);
    return vec4<f32>(linear_from_srgb(c.rgb / a) * c.a, c.a);
}
