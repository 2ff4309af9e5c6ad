#include "motion_dock.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

namespace catlas::ui {
namespace {

// ~16 frames a second: a generated motion of 20-60 compliant steps plays in a few seconds.
constexpr int kFrameIntervalMs = 60;

}  // namespace

MotionDock::MotionDock(QWidget* parent)
    : QDockWidget(tr("Motion"), parent), titleLabel_(new QLabel), frameLabel_(new QLabel),
      slider_(new QSlider(Qt::Horizontal)), playButton_(new QToolButton) {
  setObjectName(QStringLiteral("MotionDock"));
  titleLabel_->setWordWrap(true);
  playButton_->setToolTip(tr("Play / pause the transition motion (Space)"));
  playButton_->setShortcut(QKeySequence(Qt::Key_Space));
  slider_->setToolTip(tr("Scrub through the motion"));
  auto* controls = new QHBoxLayout;
  controls->addWidget(playButton_);
  controls->addWidget(slider_, 1);
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(titleLabel_);
  layout->addLayout(controls);
  layout->addWidget(frameLabel_);
  setWidget(content);
  timer_.setInterval(kFrameIntervalMs);
  connect(&timer_, &QTimer::timeout, this, &MotionDock::advance);
  connect(playButton_, &QToolButton::clicked, this, [this] { isPlaying() ? pause() : play(); });
  connect(slider_, &QSlider::valueChanged, this, &MotionDock::setFrame);
  clear();
}

void MotionDock::clear() {
  timer_.stop();
  title_.clear();
  poses_.clear();
  arcStarts_.clear();
  arcTitles_.clear();
  frame_ = -1;
  titleLabel_->setText(tr("Click an arc of the graph to play its transition motion."));
  updateControls();
}

void MotionDock::setMotion(const QString& title, std::vector<Pose> poses, std::vector<int> arcStarts,
                           QStringList arcTitles) {
  timer_.stop();
  title_ = title;
  poses_ = std::move(poses);
  arcStarts_ = arcStarts.empty() ? std::vector<int>{0} : std::move(arcStarts);
  arcTitles_ = std::move(arcTitles);
  titleLabel_->setText(title_);
  frame_ = -1;
  updateControls();
  setFrame(0);
}

int MotionDock::arcOfFrame(int frame) const {
  int arc = 0;
  for (size_t i = 0; i < arcStarts_.size(); ++i)
    if (frame >= arcStarts_[i]) arc = int(i);
  return arc;
}

QString MotionDock::frameText() const {
  if (poses_.empty()) return {};
  const QString frameOf = tr("frame %1 / %2").arg(frame_ + 1).arg(poses_.size());
  const QString arc = arcTitles_.value(arcOfFrame(frame_));
  return arc.isEmpty() ? frameOf : arc + QStringLiteral(" \u2014 ") + frameOf;
}

void MotionDock::setFrame(int frame) {
  if (poses_.empty()) return;
  frame = std::clamp(frame, 0, int(poses_.size()) - 1);
  if (frame == frame_) return;
  frame_ = frame;
  updateControls();
  Q_EMIT frameShown(frame_, poses_[size_t(frame_)], frameText());
}

void MotionDock::play() {
  if (poses_.size() < 2) return;
  if (frame_ >= int(poses_.size()) - 1) setFrame(0);  // play again from the start
  timer_.start();
  updateControls();
}

void MotionDock::pause() {
  timer_.stop();
  updateControls();
}

void MotionDock::advance() {
  setFrame(frame_ + 1);
  if (frame_ >= int(poses_.size()) - 1) {
    timer_.stop();
    updateControls();
    Q_EMIT finished();
  }
}

void MotionDock::updateControls() {
  const QSignalBlocker block(slider_);  // moving the handle here must not re-enter setFrame
  slider_->setRange(0, std::max(0, int(poses_.size()) - 1));
  slider_->setValue(std::max(frame_, 0));
  slider_->setEnabled(poses_.size() > 1);
  playButton_->setEnabled(poses_.size() > 1);
  playButton_->setIcon(style()->standardIcon(isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  playButton_->setText(isPlaying() ? tr("Pause") : tr("Play"));
  frameLabel_->setText(frameText());
}

}  // namespace catlas::ui
