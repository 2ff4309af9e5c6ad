#pragma once
// The "Motion" dock: plays a recorded transition motion (an arc's poses, or a planned path's arcs one
// after another) in the 3D view: play / pause, a scrub slider, the frame number and which arc the
// frame belongs to. It only steps through poses; the window shows each one (with analyse() for the
// live CF), so the dock holds no geometry.
#include <QDockWidget>
#include <QTimer>
#include <vector>

#include "contact/pose.h"

class QLabel;
class QSlider;
class QToolButton;

namespace catlas::ui {

class MotionDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit MotionDock(QWidget* parent = nullptr);

  // A motion of poses; arcStarts[i] is the first frame of its i-th arc and arcTitles[i] its name
  // ("arc 3: state 1 → state 2"). Shows frame 0 and stops any playback.
  void setMotion(const QString& title, std::vector<Pose> poses, std::vector<int> arcStarts = {0},
                 QStringList arcTitles = {});
  void clear();

  int frameCount() const { return int(poses_.size()); }
  int frame() const { return frame_; }
  bool isPlaying() const { return timer_.isActive(); }
  QString title() const { return title_; }
  QString frameText() const;  // "arc 3: state 1 → state 2 — frame 5 / 20"
  QSlider* slider() const { return slider_; }
  QToolButton* playButton() const { return playButton_; }
  void setFrameInterval(int milliseconds) { timer_.setInterval(milliseconds); }

 public Q_SLOTS:
  void play();
  void pause();
  void setFrame(int frame);

 Q_SIGNALS:
  // The pose to show (emitted for every frame change: playback, scrubbing, setMotion).
  void frameShown(int frame, const catlas::Pose& pose, const QString& caption);
  void finished();

 private:
  void advance();
  void updateControls();
  int arcOfFrame(int frame) const;

  QString title_;
  std::vector<Pose> poses_;
  std::vector<int> arcStarts_;
  QStringList arcTitles_;
  int frame_ = -1;
  QTimer timer_;
  QLabel* titleLabel_;
  QLabel* frameLabel_;
  QSlider* slider_;
  QToolButton* playButton_;
};

}  // namespace catlas::ui
