#include "gui/unsaved_banner.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStyle>
#include <utility>

namespace ulel::app {

UnsavedBanner::UnsavedBanner(std::function<bool()> save, std::function<void()> discard, QWidget* parent)
    : QFrame(parent), save_(std::move(save)), discard_(std::move(discard)) {
  setObjectName(QStringLiteral("unsavedBanner"));
  setFrameShape(QFrame::StyledPanel);
  setStyleSheet(QStringLiteral("#unsavedBanner { background: #fff4e0; border: 2px solid #c77700; }"));
  auto* h = new QHBoxLayout(this);
  icon_ = new QLabel(this);
  const int px = style()->pixelMetric(QStyle::PM_LargeIconSize);
  icon_->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning).pixmap(px, px));
  h->addWidget(icon_, 0, Qt::AlignTop);
  text_ = new QLabel(this);
  text_->setObjectName(QStringLiteral("unsavedText"));
  text_->setWordWrap(true);
  h->addWidget(text_, 1);
  const auto button = [this, h](const char* name, QStyle::StandardPixmap icon) {
    auto* b = new QPushButton(this);
    b->setObjectName(QString::fromLatin1(name));
    b->setIcon(style()->standardIcon(icon));
    b->setMinimumHeight(40);
    h->addWidget(b, 0, Qt::AlignVCenter);
    return b;
  };
  save_button_ = button("unsavedSaveButton", QStyle::SP_DialogSaveButton);
  discard_button_ = button("unsavedDiscardButton", QStyle::SP_DialogDiscardButton);
  cancel_button_ = button("unsavedCancelButton", QStyle::SP_DialogCancelButton);
  connect(save_button_, &QPushButton::clicked, this, [this] {
    if (!save_()) return;  // refused: the form says why, the question stays
    auto proceed = std::exchange(proceed_, {});
    dismiss();
    if (proceed) proceed();
  });
  connect(discard_button_, &QPushButton::clicked, this, [this] {
    auto proceed = std::exchange(proceed_, {});
    dismiss();
    discard_();
    if (proceed) proceed();
  });
  connect(cancel_button_, &QPushButton::clicked, this, [this] { dismiss(); });
  retranslate();
  hide();
}

void UnsavedBanner::ask(const QString& what, std::function<void()> proceed) {
  what_ = what;
  proceed_ = std::move(proceed);
  asking_ = true;
  retranslate();
  show();
}

void UnsavedBanner::dismiss() {
  proceed_ = {};
  asking_ = false;
  hide();
}

bool UnsavedEditsPage::requestLeave(std::function<void()> proceed) {
  if (!hasUnsavedChanges()) return true;
  unsaved_->ask(unsavedWhat(), std::move(proceed));
  return false;
}

void UnsavedBanner::retranslate() {
  text_->setText(tr("Unsaved changes: %1. Save them, discard them, or keep editing?").arg(what_));
  save_button_->setText(tr("Save"));
  discard_button_->setText(tr("Discard"));
  cancel_button_->setText(tr("Keep editing"));
}

}  // namespace ulel::app
