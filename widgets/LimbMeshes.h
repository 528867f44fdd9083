#pragma once

#include <vector>

namespace ms {

// Unit meshes the OpenGL viewport draws every bone and joint with, shaped per draw by the
// vertex shader, so a skeleton of any size costs two small buffers. Three floats a vertex.
struct LimbMesh
{
    std::vector<float> vertices;
    std::vector<unsigned> indices; // triangles
};

// A tube along +y from 0 to 1: each vertex is (cos a, t, sin a), so that the shader can give
// it a radius that tapers from the parent joint to the child.
LimbMesh unitTube(int segments);
// A sphere of radius 1: each vertex is its own normal.
LimbMesh unitSphere(int slices, int stacks);

} // namespace ms
