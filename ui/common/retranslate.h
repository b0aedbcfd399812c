#pragma once
// Texts that follow the interface language in place. A binding sets its texts now and again on
// every QEvent::LanguageChange (Qt sends it to each window and, from there, to every child object
// once a translator is installed or removed), so switching the language keeps every widget with
// its values, selections, page, plots and the run in progress. Texts rendered from state (status
// lines, summaries) are bound by key: the next binding with that key replaces the previous one,
// and a language change re-renders from the state the lambda holds.
#include <QComboBox>
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>

class QLabel;
class QAbstractItemModel;

namespace rb::ui {

// Calls `apply` now and on every language change `target` sees; lives as long as `target`.
// A target that is not a widget (an action, a model) hears the change through the nearest widget
// among its parents.
void retranslate(QObject* target, std::function<void()> apply);
// Keyed: replaces the binding made earlier on `target` with the same `key`.
void retranslate(QObject* target, const char* key, std::function<void()> apply);

// The usual texts: anything with setText (labels, buttons, actions), setTitle (group boxes,
// wizard pages, menus), setToolTip. Each is keyed by what it sets, so a later call for the same
// widget replaces it (a status line set from new state).
template <typename Widget>
void bindText(Widget* widget, std::function<QString()> text) {
  retranslate(widget, "text", [widget, text] { widget->setText(text()); });
}
template <typename Widget>
void bindTitle(Widget* widget, std::function<QString()> title) {
  retranslate(widget, "title", [widget, title] { widget->setTitle(title()); });
}
template <typename Widget>
void bindToolTip(Widget* widget, std::function<QString()> tip) {
  retranslate(widget, "toolTip", [widget, tip] { widget->setToolTip(tip()); });
}
template <typename Widget>
Widget* withText(Widget* widget, std::function<QString()> text) {
  bindText(widget, std::move(text));
  return widget;
}
template <typename Widget>
Widget* withTitle(Widget* widget, std::function<QString()> title) {
  bindTitle(widget, std::move(title));
  return widget;
}
// A model whose headers and cells are texts rendered on demand: told on a language change that
// they all changed (a model that is a child of a widget).
void retranslateModel(QAbstractItemModel* model);
// A label whose text follows the language (for form rows: QFormLayout's own labels would not).
QLabel* boundLabel(std::function<QString()> text);
// A combo box's items, translated in place: the selection stays, and an editable combo keeps
// text the operator typed that is none of the items.
void bindItems(QComboBox* combo, std::function<QStringList()> items);

// A sentence the program stored in a session (a run's end reason) in the interface language, when
// it is one the program writes in fixed words; any other text as stored.
QString storedText(const QString& text);

}  // namespace rb::ui
