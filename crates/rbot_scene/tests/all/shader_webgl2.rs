//! The 3D viewport's shader must run on WebGL2, where wgpu translates WGSL to GLSL ES 3.00 with
//! naga. This translates every entry point the same way, so a construct WebGL2 cannot run (storage
//! buffers, unsupported builtins, …) fails here, natively, instead of as a blank view in a browser.

use naga::back::glsl;
use naga::valid::{Capabilities, ValidationFlags, Validator};

const SHADER: &str = include_str!("../../src/view3d/shader.wgsl");

#[test]
fn every_entry_point_translates_to_glsl_es_300() {
    let module = naga::front::wgsl::parse_str(SHADER).expect("the shader parses");
    let info = Validator::new(ValidationFlags::all(), Capabilities::empty())
        .validate(&module)
        .expect("the shader validates with no optional capabilities");
    let mut names = Vec::new();
    for ep in &module.entry_points {
        let options = glsl::Options {
            version: glsl::Version::new_gles(300),
            ..glsl::Options::default()
        };
        let pipeline = glsl::PipelineOptions {
            shader_stage: ep.stage,
            entry_point: ep.name.clone(),
            multiview: None,
        };
        let mut out = String::new();
        let mut writer = glsl::Writer::new(
            &mut out,
            &module,
            &info,
            &options,
            &pipeline,
            naga::proc::BoundsCheckPolicies::default(),
        )
        .unwrap_or_else(|e| panic!("{}: {e}", ep.name));
        writer
            .write()
            .unwrap_or_else(|e| panic!("{} does not translate to GLSL ES 3.00: {e}", ep.name));
        assert!(out.starts_with("#version 300 es"), "{}", ep.name);
        assert!(
            !out.contains("buffer "),
            "{}: no storage buffers on WebGL2",
            ep.name
        );
        names.push(ep.name.clone());
    }
    names.sort();
    assert_eq!(
        names,
        [
            "fs_blit",
            "fs_blit_srgb",
            "fs_line",
            "fs_mesh",
            "vs_blit",
            "vs_line",
            "vs_mesh"
        ],
        "every pipeline's entry points were checked"
    );
}
