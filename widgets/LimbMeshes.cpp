#include "LimbMeshes.h"

#include <cmath>
#include <numbers>

namespace ms {

LimbMesh unitTube(int segments)
{
    LimbMesh mesh;
    for (int i = 0; i <= segments; ++i) {
        const double a = 2 * std::numbers::pi * i / segments;
        for (int end = 0; end < 2; ++end)
            mesh.vertices.insert(mesh.vertices.end(),
                                 {float(std::cos(a)), float(end), float(std::sin(a))});
    }
    for (int i = 0; i < segments; ++i) {
        const unsigned a = unsigned(2 * i), b = a + 1, c = a + 2, d = a + 3;
        mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
    return mesh;
}

LimbMesh unitSphere(int slices, int stacks)
{
    LimbMesh mesh;
    for (int s = 0; s <= stacks; ++s) {
        const double polar = std::numbers::pi * s / stacks;
        for (int i = 0; i <= slices; ++i) {
            const double a = 2 * std::numbers::pi * i / slices;
            mesh.vertices.insert(mesh.vertices.end(),
                                 {float(std::sin(polar) * std::cos(a)), float(std::cos(polar)),
                                  float(std::sin(polar) * std::sin(a))});
        }
    }
    const unsigned row = unsigned(slices + 1);
    for (int s = 0; s < stacks; ++s)
        for (int i = 0; i < slices; ++i) {
            const unsigned a = unsigned(s) * row + unsigned(i), b = a + 1, c = a + row, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
    return mesh;
}

} // namespace ms
