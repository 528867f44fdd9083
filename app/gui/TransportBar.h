#pragma once

#include <QWidget>

class QAbstractButton;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace ms {

class Playback;

// Play/pause, loop, speed, a scrub slider and the frame counter for one Playback.
class TransportBar : public QWidget
{
    Q_OBJECT
public:
    explicit TransportBar(Playback *playback, QWidget *parent = nullptr);

    QSlider *slider() const { return m_slider; }
    QAbstractButton *playButton() const { return m_play; }
    // Shows the counter again (the frame numbering changed).
    void refresh() { updateClip(); }

protected:
    void changeEvent(QEvent *event) override; // LanguageChange: retranslateUi()

private:
    void retranslateUi();
    void updateFrame(int frame);
    void updateClip();

    Playback *m_playback;
    QAbstractButton *m_back;
    QAbstractButton *m_forward;
    QAbstractButton *m_play;
    QAbstractButton *m_loop;
    QDoubleSpinBox *m_speed;
    QSlider *m_slider;
    QLabel *m_counter;
};

} // namespace ms
