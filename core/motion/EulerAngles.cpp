#include "motion/EulerAngles.h"

#include <cmath>
#include <numbers>

namespace ms {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

Eigen::Vector3d axisVector(int axis)
{
    return Eigen::Vector3d::Unit(axis);
}

double wrapNear(double angle, double reference)
{
    return angle + 360.0 * std::round((reference - angle) / 360.0);
}
} // namespace

bool EulerOrder::parse(const QString &text, EulerOrder &order)
{
    if (text.size() != 3)
        return false;
    bool seen[3] = {false, false, false};
    for (int i = 0; i < 3; ++i) {
        const QChar c = text[i].toUpper();
        const int axis = c == u'X' ? 0 : c == u'Y' ? 1 : c == u'Z' ? 2 : -1;
        if (axis < 0 || seen[axis])
            return false;
        seen[axis] = true;
        order.axes[i] = axis;
    }
    return true;
}

QString EulerOrder::toString() const
{
    QString s;
    for (int a : axes)
        s += QChar(u'X' + a);
    return s;
}

Eigen::Quaterniond quaternionFromEulerDegrees(const EulerOrder &order, const Eigen::Vector3d &deg)
{
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (int i = 0; i < 3; ++i)
        q = q * Eigen::Quaterniond(Eigen::AngleAxisd(deg[i] / kDeg, axisVector(order.axes[i])));
    return q;
}

Eigen::Vector3d eulerDegreesFromQuaternion(const EulerOrder &order, const Eigen::Quaterniond &q,
                                           const Eigen::Vector3d *previous)
{
    const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
    Eigen::Vector3d a = m.eulerAngles(order.axes[0], order.axes[1], order.axes[2]) * kDeg;
    // Eigen returns the first angle in [0, 180]; the twin solution (a0+180, 180-a1, a2+180)
    // describes the same rotation for every Tait-Bryan order and covers the other half.
    Eigen::Vector3d b(a[0] + 180.0, 180.0 - a[1], a[2] + 180.0);
    const Eigen::Vector3d reference = previous ? *previous : Eigen::Vector3d::Zero();
    auto settle = [&](Eigen::Vector3d v) {
        for (int k = 0; k < 3; ++k)
            v[k] = wrapNear(v[k], reference[k]);
        return v;
    };
    a = settle(a);
    b = settle(b);
    if ((b - reference).squaredNorm() < (a - reference).squaredNorm())
        return b;
    return a;
}

} // namespace ms
