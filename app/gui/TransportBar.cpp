#include "gui/TransportBar.h"

#include "models/FrameNumbering.h"
#include "playback/Playback.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

namespace ms {

TransportBar::TransportBar(Playback *playback, QWidget *parent)
    : QWidget(parent), m_playback(playback)
{
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);

    auto button = [&](QStyle::StandardPixmap icon) {
        auto *b = new QToolButton(this);
        b->setIcon(style()->standardIcon(icon));
        b->setAutoRaise(true);
        layout->addWidget(b);
        return b;
    };
    QToolButton *back = button(QStyle::SP_MediaSkipBackward);
    m_back = back;
    m_play = button(QStyle::SP_MediaPlay);
    QToolButton *forward = button(QStyle::SP_MediaSkipForward);
    m_forward = forward;
    auto *loop = button(QStyle::SP_BrowserReload);
    loop->setCheckable(true);
    loop->setChecked(playback->loops());
    m_loop = loop;

    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setToolTip(tr("Drag to scrub"));
    layout->addWidget(m_slider, 1);
    m_counter = new QLabel(this);
    m_counter->setMinimumWidth(
        fontMetrics().horizontalAdvance(QStringLiteral("00000 / 00000  00.00 s")));
    layout->addWidget(m_counter);
    m_speed = new QDoubleSpinBox(this);
    m_speed->setRange(0.05, 4.0);
    m_speed->setSingleStep(0.25);
    m_speed->setValue(playback->speed());
    m_speed->setSuffix(QStringLiteral("×"));
    layout->addWidget(m_speed);
    retranslateUi();

    connect(back, &QToolButton::clicked, playback, &Playback::stepBackward);
    connect(forward, &QToolButton::clicked, playback, &Playback::stepForward);
    connect(m_play, &QToolButton::clicked, playback, &Playback::togglePlaying);
    connect(loop, &QToolButton::toggled, playback, &Playback::setLoop);
    connect(m_speed, &QDoubleSpinBox::valueChanged, playback, &Playback::setSpeed);
    connect(m_slider, &QSlider::valueChanged, playback, &Playback::setFrame);
    connect(playback, &Playback::frameChanged, this, &TransportBar::updateFrame);
    connect(playback, &Playback::playingChanged, this, [this](bool playing) {
        m_play->setIcon(
            style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    updateClip();
}

void TransportBar::updateClip()
{
    m_slider->setRange(0, std::max(0, m_playback->frameCount() - 1));
    updateFrame(m_playback->frame());
}

void TransportBar::updateFrame(int frame)
{
    if (m_slider->maximum() != std::max(0, m_playback->frameCount() - 1))
        m_slider->setRange(0, std::max(0, m_playback->frameCount() - 1));
    const QSignalBlocker blocker(m_slider);
    m_slider->setValue(frame);
    // "frame / last frame", numbered as the settings say (FrameNumbering).
    m_counter->setText(tr("%1 / %2  %3 s")
                           .arg(FrameNumbering::shown(frame))
                           .arg(FrameNumbering::shown(std::max(0, m_playback->frameCount() - 1)))
                           .arg(QLocale().toString(frame / m_playback->fps(), 'f', 2)));
}

void TransportBar::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        updateClip();
    }
    QWidget::changeEvent(event);
}

void TransportBar::retranslateUi()
{
    m_back->setToolTip(tr("Previous frame (,)"));
    m_play->setToolTip(tr("Play / pause (Space)"));
    m_forward->setToolTip(tr("Next frame (.)"));
    m_loop->setToolTip(tr("Loop"));
    m_slider->setToolTip(tr("Drag to scrub"));
    m_speed->setToolTip(tr("Playback speed"));
}

} // namespace ms
