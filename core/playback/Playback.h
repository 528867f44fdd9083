#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace ms {

// The transport of a player: current frame, play/pause, loop and speed. Time advances by the
// wall clock, not by timer ticks, so playback keeps the motion's real speed on a busy machine
// (frames are skipped rather than slowed down).
class Playback : public QObject
{
    Q_OBJECT
public:
    explicit Playback(QObject *parent = nullptr);

    void setClip(int frameCount, double fps);
    int frameCount() const { return m_frameCount; }
    double fps() const { return m_fps; }
    int frame() const { return m_frame; }
    bool isPlaying() const { return m_timer.isActive(); }
    bool loops() const { return m_loop; }
    double speed() const { return m_speed; }

public slots:
    void setFrame(int frame);
    void play();
    void pause();
    void togglePlaying();
    void setLoop(bool loop);
    void setSpeed(double speed);
    void stepForward();
    void stepBackward();

signals:
    void frameChanged(int frame);
    void playingChanged(bool playing);

private:
    void tick();

    QTimer m_timer;
    QElapsedTimer m_clock;
    double m_startFrame = 0;
    int m_frameCount = 0;
    double m_fps = 30;
    int m_frame = 0;
    bool m_loop = true;
    double m_speed = 1.0;
};

} // namespace ms
