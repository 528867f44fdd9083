#include "GlSkeletonRenderer.h"

#include "GlSkeletonShaders.h"
#include "LimbMeshes.h"
#include "OrbitCamera.h"
#include "SidePalette.h"
#include "SkeletonFigure.h"

#include <Eigen/Geometry>
#include <QColor>

#include <algorithm>
#include <cmath>

namespace ms {

namespace {
// How much thinner a limb is at its child end.
constexpr double kTaper = 0.72;
const QColor kContactColor(255, 196, 92);

void setMatrix(QOpenGLFunctions *gl, QOpenGLShaderProgram &program, const char *name,
               const Eigen::Matrix4f &m)
{
    gl->glUniformMatrix4fv(program.uniformLocation(name), 1, GL_FALSE, m.data());
}

QVector3D qvec(const Eigen::Vector3d &v)
{
    return {float(v.x()), float(v.y()), float(v.z())};
}

QVector3D rgb(const QColor &c)
{
    return {float(c.redF()), float(c.greenF()), float(c.blueF())};
}

QColor sideColor(const SkeletonFigure &figure, int joint)
{
    return SidePalette::of(figure.side(joint), Ground::Dark);
}

// A rotation taking +y onto direction (unit) and translating to origin.
Eigen::Matrix4f boneFrame(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction)
{
    const Eigen::Vector3d reference =
        std::abs(direction.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x = direction.cross(reference).normalized();
    const Eigen::Vector3d z = x.cross(direction);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 0) = x;
    m.block<3, 1>(0, 1) = direction;
    m.block<3, 1>(0, 2) = z;
    m.block<3, 1>(0, 3) = origin;
    return m.cast<float>();
}

bool link(QOpenGLShaderProgram &program, const char *vertex, const char *fragment)
{
    program.addShaderFromSourceCode(QOpenGLShader::Vertex, vertex);
    program.addShaderFromSourceCode(QOpenGLShader::Fragment, fragment);
    if (program.link())
        return true;
    qWarning("GlSkeletonView: shader link failed: %s", qPrintable(program.log()));
    return false;
}
} // namespace

void GlSkeletonRenderer::initialize()
{
    initializeOpenGLFunctions();
    link(m_lit, glsl::litVertex, glsl::litFragment);
    link(m_background, glsl::backgroundVertex, glsl::backgroundFragment);
    link(m_grid, glsl::floorVertex, glsl::gridFragment);
    link(m_disc, glsl::floorVertex, glsl::discFragment);

    m_tubeIndexCount = upload(m_tubeVao, m_tubeVertices, m_tubeIndices, unitTube(24));
    m_sphereIndexCount = upload(m_sphereVao, m_sphereVertices, m_sphereIndices, unitSphere(24, 16));

    const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    m_quadVao.create();
    m_quadVao.bind();
    m_quadVertices.create();
    m_quadVertices.bind();
    m_quadVertices.allocate(corners, sizeof(corners));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    m_quadVao.release();
    m_emptyVao.create(); // core profile draws nothing without a bound array object
}

int GlSkeletonRenderer::upload(QOpenGLVertexArrayObject &vao, QOpenGLBuffer &vertices,
                               QOpenGLBuffer &indices, const LimbMesh &mesh)
{
    vao.create();
    vao.bind();
    vertices.create();
    vertices.bind();
    vertices.allocate(mesh.vertices.data(), int(mesh.vertices.size() * sizeof(float)));
    indices.create();
    indices.bind();
    indices.allocate(mesh.indices.data(), int(mesh.indices.size() * sizeof(unsigned)));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    vao.release();
    return int(mesh.indices.size());
}

void GlSkeletonRenderer::destroy()
{
    for (QOpenGLVertexArrayObject *vao : {&m_tubeVao, &m_sphereVao, &m_quadVao, &m_emptyVao})
        vao->destroy();
    for (QOpenGLBuffer *buffer :
         {&m_tubeVertices, &m_tubeIndices, &m_sphereVertices, &m_sphereIndices, &m_quadVertices})
        buffer->destroy();
}

void GlSkeletonRenderer::drawBackground()
{
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    m_background.bind();
    // Neutral grey-blue, lighter above: the modelling packages' default, and what keeps the
    // red and blue limbs and the grey trunk legible.
    m_background.setUniformValue("u_top", rgb(QColor(92, 97, 106)));
    m_background.setUniformValue("u_bottom", rgb(QColor(38, 40, 45)));
    m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    m_emptyVao.release();
    m_background.release();
}

void GlSkeletonRenderer::drawFloor(const Eigen::Matrix4f &viewProjection,
                                   const SkeletonFigure &figure, bool grid, bool shadows)
{
    const double floor = figure.floor(), bodyHeight = figure.bodyHeight();
    // The floor writes no depth: it lies under everything, and the limbs drawn after it
    // simply cover it.
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    // Colour blends, alpha stays opaque: the widget is composited into the window by its
    // alpha, and a translucent floor would let the window show through.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    m_quadVao.bind();
    if (grid) {
        m_grid.bind();
        setMatrix(this, m_grid, "u_viewProjection", viewProjection);
        const Eigen::Vector3d center(figure.extentCenter().x(), floor, figure.extentCenter().z());
        m_grid.setUniformValue("u_centre", qvec(center));
        const float extent = float(figure.extent());
        m_grid.setUniformValue("u_radii", QVector2D(extent, extent));
        // Ten minor lines a major one, the major lines about a body height apart (1 m).
        const double spacing = std::pow(10.0, std::round(std::log10(bodyHeight * 0.06)));
        m_grid.setUniformValue("u_spacing", float(spacing));
        m_grid.setUniformValue("u_origin", QVector2D(0, 0));
        m_grid.setUniformValue("u_lineColor", rgb(QColor(200, 204, 212)));
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        m_grid.release();
    }
    if (shadows) {
        const std::vector<Eigen::Vector3d> &positions = figure.pose().positions;
        m_disc.bind();
        setMatrix(this, m_disc, "u_viewProjection", viewProjection);
        // A soft shadow under the whole body, lighter as the body leaves the ground.
        Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
        for (const SkeletonFigure::Bone &bone : figure.bones()) {
            low = low.cwiseMin(positions[size_t(bone.joint)]);
            high = high.cwiseMax(positions[size_t(bone.joint)]);
        }
        if (!figure.bones().empty()) {
            const double lift = std::clamp((low.y() - floor) / bodyHeight, 0.0, 1.0);
            const Eigen::Vector3d center(0.5 * (low.x() + high.x()), floor,
                                         0.5 * (low.z() + high.z()));
            drawDisc(center, 0.5 * (high.x() - low.x()) + 0.18 * bodyHeight,
                     0.5 * (high.z() - low.z()) + 0.18 * bodyHeight,
                     QColor(0, 0, 0, int(150 * (1 - 0.7 * lift))), false);
        }
        // Under each foot a darker spot, and a ring when it stands on the ground.
        for (size_t side = 0; side < 2; ++side) {
            const std::vector<int> &foot = figure.feet()[side];
            if (foot.empty())
                continue;
            Eigen::Vector3d center = Eigen::Vector3d::Zero();
            double lowest = 1e300;
            for (int j : foot) {
                center += positions[size_t(j)];
                lowest = std::min(lowest, positions[size_t(j)].y());
            }
            center /= double(foot.size());
            center.y() = floor;
            const double height = std::clamp((lowest - floor) / (0.3 * bodyHeight), 0.0, 1.0);
            drawDisc(center, 0.08 * bodyHeight, 0.08 * bodyHeight,
                     QColor(0, 0, 0, int(120 * (1 - height))), false);
            if (figure.contacts()[side])
                drawDisc(center, 0.12 * bodyHeight, 0.12 * bodyHeight, kContactColor, true);
        }
        m_disc.release();
    }
    m_quadVao.release();
    glDisable(GL_BLEND);
}

void GlSkeletonRenderer::drawFloorPath(const Eigen::Matrix4f &viewProjection,
                                       const SkeletonFigure &figure,
                                       const std::vector<Eigen::Vector2d> &path,
                                       const QColor &color)
{
    if (path.size() < 2)
        return;
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    m_quadVao.bind();
    m_disc.bind();
    setMatrix(this, m_disc, "u_viewProjection", viewProjection);
    // A dot every few centimetres of a body's height, so the line reads at any zoom.
    const double step = 0.03 * figure.bodyHeight(), radius = 0.012 * figure.bodyHeight();
    double carried = 0;
    for (size_t i = 1; i < path.size(); ++i) {
        const Eigen::Vector2d from = path[i - 1], to = path[i];
        const double length = (to - from).norm();
        for (double s = carried; s < length; s += step) {
            const Eigen::Vector2d at = from + (to - from) * (s / length);
            drawDisc({at.x(), figure.floor(), at.y()}, radius, radius, color, false);
        }
        carried = std::fmod(carried - length, step);
        if (carried < 0)
            carried += step;
    }
    m_disc.release();
    m_quadVao.release();
    glDisable(GL_BLEND);
}

void GlSkeletonRenderer::drawDisc(const Eigen::Vector3d &center, double radiusX, double radiusZ,
                                  const QColor &color, bool ring)
{
    m_disc.setUniformValue("u_centre", qvec(center));
    m_disc.setUniformValue("u_radii", QVector2D(float(radiusX), float(radiusZ)));
    m_disc.setUniformValue("u_color", QVector4D(rgb(color), float(color.alphaF())));
    m_disc.setUniformValue("u_ring", ring ? 1.0f : 0.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void GlSkeletonRenderer::drawFigure(const Eigen::Matrix4f &viewProjection,
                                    const OrbitCamera &camera, const SkeletonFigure &figure)
{
    const std::vector<Eigen::Vector3d> &positions = figure.pose().positions;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    m_lit.bind();
    setMatrix(this, m_lit, "u_viewProjection", viewProjection);
    const Eigen::Matrix3d axes = camera.rotation();
    const Eigen::Vector3d right = axes.row(0), up = axes.row(1), back = axes.row(2);
    // Lights that move with the camera, as a modelling viewport's default: a key over the
    // viewer's left shoulder and a weak fill from the right.
    m_lit.setUniformValue("u_eye", qvec(camera.eye()));
    m_lit.setUniformValue("u_key", qvec((-0.45 * right + 0.75 * up + 0.6 * back).normalized()));
    m_lit.setUniformValue("u_fill", qvec((0.8 * right - 0.1 * up + 0.4 * back).normalized()));
    m_lit.setUniformValue("u_glowColor", rgb(kContactColor));
    m_lit.setUniformValue("u_glow", 0.0f);

    std::vector<double> jointRadius(positions.size(), 0.0);
    m_lit.setUniformValue("u_tube", 1);
    m_tubeVao.bind();
    for (const SkeletonFigure::Bone &bone : figure.bones()) {
        const Eigen::Vector3d &a = positions[size_t(bone.parent)];
        const Eigen::Vector3d &b = positions[size_t(bone.joint)];
        const double length = (b - a).norm();
        if (length < 1e-9)
            continue;
        const double r1 = bone.radius * (figure.side(bone.joint) == 0 ? 0.9 : kTaper);
        jointRadius[size_t(bone.parent)] =
            std::max(jointRadius[size_t(bone.parent)], double(bone.radius));
        jointRadius[size_t(bone.joint)] = std::max(jointRadius[size_t(bone.joint)], r1);
        setMatrix(this, m_lit, "u_model", boneFrame(a, (b - a) / length));
        m_lit.setUniformValue("u_shape", QVector3D(bone.radius, float(r1), float(length)));
        m_lit.setUniformValue("u_color", rgb(sideColor(figure, bone.joint)));
        glDrawElements(GL_TRIANGLES, m_tubeIndexCount, GL_UNSIGNED_INT, nullptr);
    }
    m_tubeVao.release();

    m_lit.setUniformValue("u_tube", 0);
    m_sphereVao.bind();
    std::vector<bool> planted(positions.size(), false);
    for (size_t side = 0; side < 2; ++side)
        for (int j : figure.feet()[side])
            planted[size_t(j)] = figure.contacts()[side];
    // Joints round off the limbs' ends a shade lighter, so that the bends read.
    for (size_t j = 0; j < positions.size(); ++j)
        if (jointRadius[j] > 0)
            drawSphere(positions[j], 1.08 * jointRadius[j], sideColor(figure, int(j)).lighter(112),
                       planted[j] ? 0.55f : 0.0f);
    if (figure.head() >= 0)
        drawSphere(figure.skullCenter(), SkeletonFigure::kHeadRadius * figure.bodyHeight(),
                   sideColor(figure, figure.head()), 0);
    m_sphereVao.release();
    m_lit.release();
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
}

void GlSkeletonRenderer::drawSphere(const Eigen::Vector3d &center, double radius,
                                    const QColor &color, float glow)
{
    setMatrix(this, m_lit, "u_model", boneFrame(center, Eigen::Vector3d::UnitY()));
    m_lit.setUniformValue("u_shape", QVector3D(float(radius), 0, 0));
    m_lit.setUniformValue("u_color", rgb(color));
    m_lit.setUniformValue("u_glow", glow);
    glDrawElements(GL_TRIANGLES, m_sphereIndexCount, GL_UNSIGNED_INT, nullptr);
    m_lit.setUniformValue("u_glow", 0.0f);
}

} // namespace ms
