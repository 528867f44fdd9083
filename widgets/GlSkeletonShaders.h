#pragma once

namespace ms::glsl {

// GLSL 3.30 core sources of the OpenGL viewport (Mesa's llvmpipe runs them). The limbs are lit
// like a modelling package's default viewport: a key light over the viewer's shoulder, a
// sky/ground ambient, a soft rim, so the limbs read as round without a shadow pass.
extern const char *const litVertex;
extern const char *const litFragment;
// A vertical gradient behind everything, drawn as one triangle covering the view.
extern const char *const backgroundVertex;
extern const char *const backgroundFragment;
// The ground: a grid drawn per pixel (anti-aliased, minor lines fading out where they would
// crowd) that fades towards its edge, and soft discs on it for shadows and foot contacts.
extern const char *const floorVertex;
extern const char *const gridFragment;
extern const char *const discFragment;

} // namespace ms::glsl
