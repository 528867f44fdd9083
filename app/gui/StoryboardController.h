#pragma once

#include "models/FrameReference.h"

#include <QObject>

#include <functional>

class QMenu;
class QWidget;

namespace ms {

class MotionDatabase;
class SketchSearch;
class StoryboardPanel;

// What the window does with the storyboard beyond drawing on it: sketch files opened and saved
// (File ▸ Open Sketch, Save Sketch As), a clip's pose made a keyframe (query by example: a
// drop on the storyboard, "Use This Pose as Keyframe"), and every change handed to the search.
class StoryboardController : public QObject
{
    Q_OBJECT
public:
    // database: the one open now (null for none), asked each time.
    StoryboardController(StoryboardPanel *storyboard, SketchSearch *search,
                         std::function<const MotionDatabase *()> database, QWidget *window);

    // The sketch of a file in place of the storyboard's, searched at once; a bad file is
    // reported and the storyboard stays.
    bool openSketch(const QString &path);
    // The pose at a clip's frame as a new keyframe, drawn as its stick figure.
    bool usePose(const FrameReference &frame);
    // File ▸ Open Sketch… and Save Sketch As…, at the menu's end.
    void addFileActions(QMenu *file);

signals:
    void statusMessage(const QString &message, int timeout);

private:
    void chooseSketchFile();
    void saveSketch();

    StoryboardPanel *m_storyboard;
    SketchSearch *m_search;
    std::function<const MotionDatabase *()> m_database;
    QWidget *m_window;
};

} // namespace ms
