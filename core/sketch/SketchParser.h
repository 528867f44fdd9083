#pragma once

#include "Result.h"
#include "sketch/Sketch.h"

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

namespace ms {

// The JSON of a sketch file (DESIGN.md, "Sketch file") read into a Sketch. Everything is
// checked, and the first problem is named by where it is ("keyframe 2, stroke 5, point 17: not
// a number"); SketchCensus bounds what the file holds before any of it is parsed. One parser
// reads one document.
class SketchParser
{
public:
    Result<Sketch> run(const QByteArray &json);

private:
    struct Location;

    bool fail(const QString &message);
    bool readHeader(const QJsonObject &root);
    bool readCanvas(const QJsonObject &root);
    bool readKeyframe(const QJsonValue &value, int index, SketchKeyframe &keyframe);
    bool readStroke(const QJsonValue &value, Location at, Stroke &stroke);
    bool readPoint(const QJsonValue &value, const Location &at, StrokePoint &point);
    bool readJoints(const QJsonValue &value, int keyframe, SketchJoints &joints);
    bool readAnyLimbs(const QJsonValue &value, int keyframe, AnyLimbs &any);
    bool readTrails(const QJsonValue &value, int keyframe, std::vector<Trail> &trails);
    bool readSegments(const QJsonValue &value);
    bool readPath(const QJsonValue &value);
    bool coordinate(double v, const Location &at);

    Sketch m_sketch;
    QString m_error;
    qint64 m_trailPoints = 0;
};

} // namespace ms
