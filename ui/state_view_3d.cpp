#include "state_view_3d.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>

#include "cf_labels.h"

namespace catlas::ui {
namespace {

QVector3D toQt(const Vec3& v) { return QVector3D(float(v.x()), float(v.y()), float(v.z())); }

QMatrix4x4 toQt(const Pose& p) {
  const auto m = poseToRowMajor(p);
  float values[16];
  for (int i = 0; i < 16; ++i) values[i] = float(m[size_t(i)]);
  return QMatrix4x4(values);
}

void appendRegionMarks(const ContactRegion& r, ContactMarks& marks) {
  const auto& pts = r.points;
  if (pts.empty()) return;
  if (r.pc.type == ContactType::Point || pts.size() == 1) {
    marks.dots.push_back(toQt(pts.front()));
    return;
  }
  const bool outline = r.pc.type == ContactType::Plane && pts.size() > 2;
  const size_t segments = outline ? pts.size() : pts.size() - 1;
  for (size_t i = 0; i < segments; ++i) {
    marks.segments.push_back(toQt(pts[i]));
    marks.segments.push_back(toQt(pts[(i + 1) % pts.size()]));
  }
  if (!outline) {
    marks.dots.push_back(toQt(pts.front()));
    marks.dots.push_back(toQt(pts.back()));
  }
}

ContactMarks contactMarks(const Analysis& analysis) {
  ContactMarks marks;
  for (const ContactRegion& r : analysis.regions) appendRegionMarks(r, marks);
  return marks;
}

Vec3 regionCentre(const ContactRegion& r) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : r.points) c += p;
  return r.points.empty() ? c : Vec3(c / double(r.points.size()));
}

void cornersOf(const Vec3& lo, const Vec3& hi, const Pose& pose, Vec3& boxLo, Vec3& boxHi) {
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
    const Vec3 p = pose * corner;
    boxLo = boxLo.cwiseMin(p);
    boxHi = boxHi.cwiseMax(p);
  }
}

void drawOutlinedText(QPainter& painter, const QPointF& at, const QString& text, const QColor& color) {
  QPainterPath path;
  path.addText(at, painter.font(), text);
  painter.setPen(QPen(QColor(255, 255, 255, 230), 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter.setBrush(Qt::NoBrush);
  painter.drawPath(path);
  painter.setPen(Qt::NoPen);
  painter.setBrush(color);
  painter.drawPath(path);
}

}  // namespace

StateView3D::StateView3D(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(240, 200);
}

StateView3D::~StateView3D() {
  // QOpenGLWidget's own destructor destroys the context, whose aboutToBeDestroyed would then call
  // releaseGl on a StateView3D that no longer exists (UBSan in the sanitizer suite): release here, and
  // cut the connection first.
  if (QOpenGLContext* c = context()) disconnect(c, &QOpenGLContext::aboutToBeDestroyed, this, &StateView3D::releaseGl);
  releaseGl();
}

void StateView3D::releaseGl() {
  if (!renderer_) return;
  makeCurrent();
  renderer_.reset();
  doneCurrent();
  glReady_ = false;
}

void StateView3D::setDocument(std::shared_ptr<const SceneDocument> doc) {
  doc_ = std::move(doc);
  analysis_ = {};
  pose_ = Pose::Identity();
  picked_.reset();
  pickedA_.reset();
  pickedB_.reset();
  lastPick_.clear();
  objectsDirty_ = contactsDirty_ = pickedDirty_ = true;
  fitView();
}

void StateView3D::showState(const Pose& pose, const Analysis& analysis, const QString& title) {
  pose_ = pose;
  analysis_ = analysis;
  title_ = title;
  contactsDirty_ = true;
  update();
}

QString StateView3D::currentCfText() const {
  return doc_ ? canonicalCfText(analysis_.cf, doc_->a(), doc_->b()) : QString();
}

void StateView3D::fitView() {
  if (!doc_) return;
  Vec3 lo = doc_->b().boxMin, hi = doc_->b().boxMax;
  cornersOf(doc_->a().boxMin, doc_->a().boxMax, pose_, lo, hi);
  camera_.fit(toQt(Vec3((lo + hi) / 2)), float((hi - lo).norm() / 2), float(width()) / float(std::max(height(), 1)));
  cameraFitted_ = true;
  update();
}

void StateView3D::resizeGL(int, int) {
  if (cameraFitted_) fitView();
}

void StateView3D::initializeGL() {
  if (!initializeOpenGLFunctions()) {
    glError_ = QStringLiteral("OpenGL 3.3 core profile is not available");
    return;
  }
  renderer_ = std::make_unique<GlSceneRenderer>();
  glReady_ = renderer_->initialize(this, &glError_);
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &StateView3D::releaseGl, Qt::UniqueConnection);
  objectsDirty_ = contactsDirty_ = pickedDirty_ = true;
}

void StateView3D::uploadPendingGeometry() {
  if (objectsDirty_ && doc_) renderer_->setObjects(doc_->mesh(true), doc_->a(), doc_->mesh(false), doc_->b());
  if (contactsDirty_) renderer_->setContacts(contactMarks(analysis_));
  if (pickedDirty_) renderer_->setPicked(picked_);
  objectsDirty_ = contactsDirty_ = pickedDirty_ = false;
}

RenderFrame StateView3D::currentFrame() const {
  RenderFrame f;
  f.devicePixelRatio = float(devicePixelRatioF());
  f.viewportPixels = size() * f.devicePixelRatio;
  f.view = camera_.view();
  f.projection = camera_.projection(float(width()) / float(std::max(height(), 1)));
  f.poseA = toQt(pose_);
  return f;
}

void StateView3D::paintGL() {
  QPainter painter(this);
  painter.beginNativePainting();
  if (glReady_) {
    uploadPendingGeometry();
    renderer_->render(currentFrame());
  } else {
    glClearColor(0.9f, 0.9f, 0.9f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  painter.endNativePainting();
  paintOverlay(painter);
}

void StateView3D::paintOverlay(QPainter& painter) {
  painter.setRenderHint(QPainter::Antialiasing);
  if (!glError_.isEmpty()) {
    painter.setPen(Qt::red);
    painter.drawText(rect().adjusted(10, 10, -10, -10), Qt::TextWordWrap, glError_);
    return;
  }
  if (!doc_) {
    painter.setPen(QColor(90, 90, 90));
    painter.drawText(rect(), Qt::AlignCenter, tr("Open a scene (File \u2192 Open scene\u2026)"));
    return;
  }
  paintContactLabels(painter);
  paintAxesFrame(painter);
  paintTitle(painter);
}

void StateView3D::paintContactLabels(QPainter& painter) {
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  const QFontMetricsF metrics(font);
  std::vector<QRectF> placed;  // labels already drawn: a new one moves down until it is clear of them
  for (const ContactRegion& r : analysis_.regions) {
    const auto at = projectToWidget(regionCentre(r));
    if (!at) continue;
    const QString label = QString::fromStdString(pcText(r.pc, doc_->a(), doc_->b()));
    QRectF box = metrics.boundingRect(label).translated(*at + QPointF(9, -9));
    const auto overlaps = [&] {
      return std::any_of(placed.begin(), placed.end(), [&](const QRectF& p) { return p.intersects(box); });
    };
    while (overlaps()) box.translate(0, metrics.height());
    placed.push_back(box);
    drawOutlinedText(painter, QPointF(box.left(), box.top() + metrics.ascent()), label, QColor(170, 10, 15));
  }
}

void StateView3D::paintAxesFrame(QPainter& painter) {
  const QMatrix4x4 rotation = camera_.rotationOnly();
  const QPointF origin(48, height() - 48);
  const struct { QVector3D axis; QColor color; const char* name; } axes[] = {
      {{1, 0, 0}, QColor(200, 40, 40), "x"}, {{0, 1, 0}, QColor(40, 150, 40), "y"}, {{0, 0, 1}, QColor(40, 70, 200), "z"}};
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  for (const auto& a : axes) {
    const QVector3D v = rotation.map(a.axis);
    const QPointF tip = origin + QPointF(v.x(), -v.y()) * 32;
    painter.setPen(QPen(a.color, 2.5, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(origin, tip);
    painter.drawText(tip + QPointF(v.x(), -v.y()) * 8 - QPointF(4, -4), QString::fromLatin1(a.name));
  }
}

void StateView3D::paintTitle(QPainter& painter) {
  QFont font = painter.font();
  font.setBold(false);
  painter.setFont(font);
  QString text = title_;
  const QString cf = currentCfText();
  if (!cf.isEmpty()) text += (text.isEmpty() ? QString() : QStringLiteral("   ")) + cf;
  if (analysis_.penetration) text += tr("   penetration, depth %1").arg(analysis_.depth, 0, 'g', 3);
  drawOutlinedText(painter, QPointF(10, 20), text, analysis_.penetration ? QColor(180, 0, 0) : QColor(30, 30, 30));
  if (!lastPick_.isEmpty()) drawOutlinedText(painter, QPointF(10, 40), lastPick_, QColor(20, 110, 40));
}

std::optional<QPointF> StateView3D::projectToWidget(const Vec3& pointB) const {
  const RenderFrame f = currentFrame();
  const QVector4D clip = f.projection * f.view * QVector4D(toQt(pointB), 1);
  if (clip.w() <= 0) return std::nullopt;
  const QVector3D ndc = clip.toVector3DAffine();
  return QPointF((ndc.x() + 1) / 2 * width(), (1 - ndc.y()) / 2 * height());
}

PickRay StateView3D::rayThrough(const QPointF& p) const {
  const RenderFrame f = currentFrame();
  const QMatrix4x4 inverse = (f.projection * f.view).inverted();
  const float x = float(2 * p.x() / width() - 1), y = float(1 - 2 * p.y() / height());
  const QVector3D nearPoint = inverse.map(QVector3D(x, y, -1)), farPoint = inverse.map(QVector3D(x, y, 1));
  const QVector3D d = (farPoint - nearPoint).normalized();
  return {Vec3(nearPoint.x(), nearPoint.y(), nearPoint.z()), Vec3(d.x(), d.y(), d.z())};
}

std::optional<PickHit> StateView3D::pickAt(const QPointF& widgetPosition) {
  if (!doc_) return std::nullopt;
  const auto project = [this](const Vec3& p) { return projectToWidget(p); };
  const auto hit = pickElement(*doc_, pose_, rayThrough(widgetPosition), project, widgetPosition);
  picked_.reset();
  lastPick_.clear();
  if (hit) {
    const Object& o = doc_->object(hit->ofA);
    picked_ = PickedElement{hit->ofA, hit->ref, {}};
    if (hit->ref.kind == ElementKind::Vertex) picked_->vertexPosition = toQt(o.vertices[size_t(hit->ref.index)].position);
    lastPick_ = QString::fromStdString(describeElement(o, hit->ref));
    (hit->ofA ? pickedA_ : pickedB_) = hit->ref;
  }
  pickedDirty_ = true;
  update();
  Q_EMIT elementPicked(lastPick_);
  return hit;
}

void StateView3D::mousePressEvent(QMouseEvent* e) {
  pressPosition_ = lastMousePosition_ = e->position();
  dragged_ = false;
}

void StateView3D::mouseMoveEvent(QMouseEvent* e) {
  const QPointF delta = e->position() - lastMousePosition_;
  lastMousePosition_ = e->position();
  if ((e->position() - pressPosition_).manhattanLength() > 3) dragged_ = true;
  if (doc_ && (e->buttons() & Qt::LeftButton) && (e->modifiers() & Qt::ControlModifier)) {  // move A by hand
    const Pose proposed = (e->modifiers() & Qt::ShiftModifier)
                              ? rotatedByDrag(pose_, centreOfA(), dragFrame(), delta.x(), delta.y())
                              : translatedByDrag(pose_, dragFrame(), delta.x(), delta.y());
    Q_EMIT poseDragRequested(proposed);
    return;
  }
  const bool panning = (e->buttons() & Qt::MiddleButton) ||
                       ((e->buttons() & Qt::LeftButton) && (e->modifiers() & Qt::ShiftModifier));
  if (panning) camera_.pan(float(delta.x()), float(delta.y()), size());
  else if (e->buttons() & Qt::LeftButton) camera_.orbit(float(delta.x()), float(delta.y()));
  else return;
  cameraFitted_ = false;
  update();
}

void StateView3D::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton && !dragged_) pickAt(e->position());
}

void StateView3D::wheelEvent(QWheelEvent* e) {
  if (doc_ && (e->modifiers() & Qt::ControlModifier)) {  // move A along the view, 1/50 of its size a notch
    const double step = (doc_->a().boxMax - doc_->a().boxMin).norm() / 50;
    Q_EMIT poseDragRequested(pushedAlongView(pose_, dragFrame(), -e->angleDelta().y() / 120.0, step));
    return;
  }
  camera_.zoom(float(e->angleDelta().y()) / 120.f);
  cameraFitted_ = false;
  update();
}

DragFrame StateView3D::dragFrame() const {
  QVector3D right, up, forward;
  float unitsPerPixel = 0;
  camera_.dragAxes(size(), right, up, forward, unitsPerPixel);
  const auto vec = [](const QVector3D& q) { return Vec3(q.x(), q.y(), q.z()); };
  return {vec(right), vec(up), vec(forward), double(unitsPerPixel)};
}

Vec3 StateView3D::centreOfA() const { return pose_ * Vec3((doc_->a().boxMin + doc_->a().boxMax) / 2); }

void StateView3D::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_F) fitView();
  else QOpenGLWidget::keyPressEvent(e);
}

}  // namespace catlas::ui
