#include "common/retranslate.h"

#include <QAbstractItemModel>
#include <QCoreApplication>
#include <QEvent>
#include <QLabel>
#include <QList>
#include <QWidget>

namespace rb::ui {

namespace {

// The bindings of one object, in the order they were made (a later one may build on an earlier
// one's text, e.g. a required field's asterisk).
class Retranslator : public QObject {
 public:
  explicit Retranslator(QObject* target) : QObject(target) {
    setObjectName(QStringLiteral("rb_retranslator"));
    // A widget sends LanguageChange to its child objects; any other target does not.
    if (!target->isWidgetType()) {
      for (QObject* o = target->parent(); o; o = o->parent()) {
        if (o->isWidgetType()) {
          o->installEventFilter(this);
          break;
        }
      }
    }
  }

  void set(const char* key, std::function<void()> apply) {
    apply();
    if (key) {
      for (Binding& b : bindings_) {
        if (b.key == key) {
          b.apply = std::move(apply);
          return;
        }
      }
    }
    bindings_.append({key ? QByteArray(key) : QByteArray(), std::move(apply)});
  }

 protected:
  bool event(QEvent* event) override {
    if (event->type() == QEvent::LanguageChange) applyAll();
    return QObject::event(event);
  }
  bool eventFilter(QObject*, QEvent* event) override {
    if (event->type() == QEvent::LanguageChange) applyAll();
    return false;
  }

 private:
  struct Binding {
    QByteArray key;
    std::function<void()> apply;
  };
  void applyAll() {
    // A copy: a binding may rebind texts (its own target's too) while it runs.
    const QList<Binding> bindings = bindings_;
    for (const Binding& b : bindings) b.apply();
  }
  QList<Binding> bindings_;
};

Retranslator* retranslatorOf(QObject* target) {
  for (QObject* child : target->children()) {
    if (child->objectName() == QLatin1String("rb_retranslator"))
      return static_cast<Retranslator*>(child);
  }
  return new Retranslator(target);
}

}  // namespace

void retranslate(QObject* target, std::function<void()> apply) {
  retranslatorOf(target)->set(nullptr, std::move(apply));
}

void retranslate(QObject* target, const char* key, std::function<void()> apply) {
  retranslatorOf(target)->set(key, std::move(apply));
}

QString storedText(const QString& text) {
  // The contexts whose fixed sentences end up in sessions as reasons.
  static const char* const contexts[] = {"rb::ui::RecordingPage", "rb::ui::TestWizard",
                                         "rb::hw::RecorderWorker", "rb::hw::TestLifecycle"};
  const QByteArray source = text.toUtf8();
  for (const char* context : contexts) {
    const QString translated = QCoreApplication::translate(context, source.constData());
    if (translated != text) return translated;
  }
  return text;
}

void retranslateModel(QAbstractItemModel* model) {
  retranslate(model, "model", [model] {
    const int rows = model->rowCount(), columns = model->columnCount();
    if (columns > 0) emit model->headerDataChanged(Qt::Horizontal, 0, columns - 1);
    if (rows > 0 && columns > 0)
      emit model->dataChanged(model->index(0, 0), model->index(rows - 1, columns - 1));
  });
}

QLabel* boundLabel(std::function<QString()> text) {
  return withText(new QLabel, std::move(text));
}

void bindItems(QComboBox* combo, std::function<QStringList()> items) {
  retranslate(combo, "items", [combo, items] {
    const QStringList texts = items();
    const QString typed = combo->currentText();
    const bool custom = combo->isEditable() && typed != combo->itemText(combo->currentIndex());
    for (int i = 0; i < texts.size(); ++i) {
      if (i < combo->count())
        combo->setItemText(i, texts[i]);
      else
        combo->addItem(texts[i]);
    }
    if (custom) combo->setEditText(typed);
  });
}

}  // namespace rb::ui
