#include "playback/Playback.h"

#include <algorithm>
#include <cmath>

namespace ms {

Playback::Playback(QObject *parent) : QObject(parent)
{
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setInterval(8);
    connect(&m_timer, &QTimer::timeout, this, &Playback::tick);
}

void Playback::setClip(int frameCount, double fps)
{
    pause();
    m_frameCount = std::max(0, frameCount);
    m_fps = fps > 0 ? fps : 30.0;
    m_frame = -1;
    setFrame(0);
}

void Playback::setFrame(int frame)
{
    frame = std::clamp(frame, 0, std::max(0, m_frameCount - 1));
    if (isPlaying()) {
        m_startFrame = frame;
        m_clock.restart();
    }
    if (frame == m_frame)
        return;
    m_frame = frame;
    emit frameChanged(frame);
}

void Playback::play()
{
    if (isPlaying() || m_frameCount < 2)
        return;
    if (!m_loop && m_frame >= m_frameCount - 1)
        setFrame(0);
    m_startFrame = m_frame;
    m_clock.start();
    m_timer.start();
    emit playingChanged(true);
}

void Playback::pause()
{
    if (!isPlaying())
        return;
    m_timer.stop();
    emit playingChanged(false);
}

void Playback::togglePlaying()
{
    isPlaying() ? pause() : play();
}

void Playback::setLoop(bool loop)
{
    m_loop = loop;
}

void Playback::setSpeed(double speed)
{
    if (speed <= 0)
        return;
    if (isPlaying()) {
        m_startFrame = m_frame;
        m_clock.restart();
    }
    m_speed = speed;
}

void Playback::stepForward()
{
    pause();
    setFrame(m_frame + 1 < m_frameCount ? m_frame + 1 : (m_loop ? 0 : m_frame));
}

void Playback::stepBackward()
{
    pause();
    setFrame(m_frame > 0 ? m_frame - 1 : (m_loop ? m_frameCount - 1 : 0));
}

void Playback::tick()
{
    const double elapsed = m_clock.nsecsElapsed() * 1e-9;
    double position = m_startFrame + elapsed * m_fps * m_speed;
    const int last = m_frameCount - 1;
    if (position > last) {
        if (!m_loop) {
            m_frame = last - 1; // force the signal for the final frame
            setFrame(last);
            pause();
            return;
        }
        position = std::fmod(position, double(m_frameCount));
    }
    const int frame = static_cast<int>(std::floor(position));
    if (frame != m_frame) {
        m_frame = frame;
        emit frameChanged(frame);
    }
}

} // namespace ms
