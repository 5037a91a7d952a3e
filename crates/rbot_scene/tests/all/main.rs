//! rbot_scene's integration tests, in one binary: the cell grid and the 3D viewport on lavapipe,
//! and the shader translated to GLSL ES 3.00 as WebGL2 needs.

mod cell_grid;
mod shader_webgl2;
mod view3d;
