#include "seeds_dock.h"

#include <QHBoxLayout>
#include <QInputDialog>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "cf_labels.h"

namespace catlas::ui {
namespace {

QString seedLine(int index, const SeedEntry& e, const SceneDocument& doc) {
  const QString cf = canonicalCfText(e.seed.cf, doc.a(), doc.b());
  const QString status = e.realised.ok ? QObject::tr("realised") : QObject::tr("not realised");
  return QStringLiteral("%1. %2  (%3)").arg(index + 1).arg(cf, status);
}

}  // namespace

SeedsDock::SeedsDock(QWidget* parent)
    : QDockWidget(tr("Seeds"), parent), list_(new QListWidget), addShown_(new QPushButton(tr("Add shown state"))),
      addTyped_(new QPushButton(tr("Add CF\u2026"))), remove_(new QPushButton(tr("Remove"))),
      find_(new QPushButton(tr("Find seeds"))) {
  setObjectName(QStringLiteral("SeedsDock"));
  addShown_->setToolTip(tr("Add the state shown in the 3D view (its CF and pose) as a seed"));
  addTyped_->setToolTip(tr("Type a contact formation, e.g. {(fA0-P-fB0,1)}; it is realised from the shown pose"));
  find_->setToolTip(tr("Sample random contacts and settle each into a locally most constrained CF "
                       "(A moved in contact until no further contact joins); adds the most constrained as seeds"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(addShown_);
  buttons->addWidget(addTyped_);
  buttons->addWidget(remove_);
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(list_);
  layout->addLayout(buttons);
  layout->addWidget(find_);  // a row of its own: the dock stays as narrow as its three edit buttons
  setWidget(content);
  connect(list_, &QListWidget::itemClicked, this, [this] { Q_EMIT seedActivated(list_->currentRow()); });
  connect(addShown_, &QPushButton::clicked, this, &SeedsDock::addShownStateRequested);
  connect(addTyped_, &QPushButton::clicked, this, &SeedsDock::askForCf);
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (list_->currentRow() >= 0) Q_EMIT removeRequested(list_->currentRow());
  });
  connect(find_, &QPushButton::clicked, this, &SeedsDock::findSeedsRequested);
  connect(&finder_, &QFutureWatcher<std::vector<SampledCF>>::finished, this, [this] {
    find_->setEnabled(true);
    find_->setText(tr("Find seeds"));
    if (searchEpoch_ == epoch_) Q_EMIT seedsFound(finder_.result());
  });
}

void SeedsDock::findSeeds(const ContactModel& model, int count) {
  if (finder_.isRunning()) return;
  find_->setEnabled(false);
  find_->setText(tr("Finding\u2026"));
  searchEpoch_ = epoch_;
  finder_.setFuture(QtConcurrent::run([&model, count] { return automaticSeeds(model, count, 1); }));
}

void SeedsDock::cancelFinding() {
  ++epoch_;
  finder_.waitForFinished();
}

void SeedsDock::setSeeds(const std::vector<SeedEntry>& seeds, const SceneDocument* doc) {
  list_->clear();
  if (!doc) return;
  for (size_t i = 0; i < seeds.size(); ++i) {
    auto* item = new QListWidgetItem(seedLine(int(i), seeds[i], *doc), list_);
    if (!seeds[i].realised.ok) item->setToolTip(QString::fromStdString(seeds[i].realised.message));
  }
}

int SeedsDock::seedCount() const { return list_->count(); }
int SeedsDock::currentSeed() const { return list_->currentRow(); }
void SeedsDock::setCurrentSeed(int index) { list_->setCurrentRow(index); }

void SeedsDock::askForCf() {
  bool ok = false;
  const QString text = QInputDialog::getText(this, tr("Add seed"), tr("Contact formation:"), QLineEdit::Normal,
                                             QStringLiteral("{(fA0-P-fB0,1)}"), &ok);
  if (ok && !text.trimmed().isEmpty()) Q_EMIT addTypedCfRequested(text.trimmed());
}

}  // namespace catlas::ui
