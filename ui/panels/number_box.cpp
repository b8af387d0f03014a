#include "panels/number_box.hpp"

#include <cfloat>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <QApplication>
#include <QCoreApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPalette>
#include <QRegularExpression>
#include <QStatusTipEvent>
#include <QStyle>
#include <QStyleOptionSpinBox>

#include "common/value_check.hpp"
#include "scenario/parameter_paths.hpp"

namespace wmr::ui {

namespace {

/// The number in a box's text: its prefix and suffix (or what is left of the suffix while it is
/// being deleted) taken off, spaces trimmed.
QString bare(QString text, const QString& prefix, const QString& suffix) {
  if (!prefix.isEmpty() && text.startsWith(prefix)) text.remove(0, prefix.size());
  for (int k = suffix.size(); k > 0; --k)
    if (text.endsWith(suffix.left(k))) {
      text.chop(k);
      break;
    }
  return text.trimmed();
}

enum class Reading { Number, Partial, Invalid };

struct Read {
  Reading kind = Reading::Invalid;
  double value = 0.0;
};

/// A number as a person types it (parseDecimal: "0.5", "-3", "5e-5"); a text on the way to one
/// ("", "-", "5e", "5e-") is partial, and so is one beyond a double ("1e400"), which the box
/// refuses when the edit ends; anything else is no number.
Read readNumber(const QString& text) {
  static const QRegularExpression on_the_way(R"(^[+-]?\d*\.?\d*([eE][+-]?\d*)?$)");
  if (text.isEmpty()) return {Reading::Partial};
  // A decimal comma (a German keypad's key) is kept and refused when the edit ends, never dropped
  // keystroke by keystroke (which turned "0,5" into 5): the decimal point is '.'.
  if (text.contains(',')) return {Reading::Partial};
  const std::string s = text.toStdString();
  if (looksDecimal(s)) {
    try {
      return {Reading::Number, parseDecimal("", s)};
    } catch (const std::invalid_argument&) {
      return {Reading::Partial};
    }
  }
  return {on_the_way.match(text).hasMatch() ? Reading::Partial : Reading::Invalid};
}

QString shown(double value) { return QString::fromStdString(formatNumber(value)); }

/// Turns a box red with the refusal in its tooltip and the window's status bar, or back.
void mark(QAbstractSpinBox* box, QLineEdit* edit, const QString& refusal, const QString& tip) {
  box->setProperty("refused", !refusal.isEmpty());
  QPalette palette = edit->palette();
  palette.setColor(QPalette::Base, refusal.isEmpty() ? box->palette().color(QPalette::Base) : QColor(248, 215, 218));
  edit->setPalette(palette);
  box->setToolTip(refusal.isEmpty() ? tip : refusal + (tip.isEmpty() ? "" : "\n\n" + tip));
  if (!refusal.isEmpty()) {
    QStatusTipEvent event(refusal);  // the main window's status bar shows it
    QCoreApplication::sendEvent(box, &event);
  }
}

/// The end of an edit: a text fixup() refused marks the box and is returned, to be signalled; a
/// value taken clears the mark. `tip` keeps the box's own tooltip while it is marked.
QString endEdit(QAbstractSpinBox* box, QLineEdit* edit, QString& refused_text, QString& refusal, QString& tip,
                const QString& expected, const QString& kept) {
  if (refused_text.isEmpty()) {
    if (!refusal.isEmpty()) {
      refusal.clear();
      mark(box, edit, refusal, tip);
    }
    return {};
  }
  const QString typed = bare(refused_text, box->property("prefix").toString(), box->property("suffix").toString());
  refused_text.clear();
  if (refusal.isEmpty()) tip = box->toolTip();
  refusal = "'" + typed + "' refused: expected " + expected + "; the box keeps " + kept;
  mark(box, edit, refusal, tip);
  return refusal;
}

}  // namespace

NumberBox::NumberBox(QWidget* parent) : QDoubleSpinBox(parent) {
  // Exact: QDoubleSpinBox rounds every value to its decimals (to these, a double's whole range).
  QDoubleSpinBox::setDecimals(DBL_MAX_10_EXP + DBL_DIG);
  // Taken when the edit ends (Return, or the focus leaves), never keystroke by keystroke: "1e308"
  // would pass through 1, 1000 … on the way to its refusal, and keep one of those.
  setKeyboardTracking(false);
  connect(this, &QAbstractSpinBox::editingFinished, this, &NumberBox::finishEdit);
  // A text refused on the way (an arrow key re-reads the text too) is forgotten once typing goes on.
  connect(lineEdit(), &QLineEdit::textEdited, this, [this] { refused_text_.clear(); });

}

void NumberBox::setHelp(const QString& help) {
  tip_ = help;
  setToolTip(refusal_.isEmpty() ? help : refusal_ + (help.isEmpty() ? "" : "\n\n" + help));
}

void NumberBox::setShownDecimals(int decimals) {
  shown_decimals_ = decimals;
  updateGeometry();  // its texts, so its size hint
  setValue(value());  // the text again
  lineEdit()->setText(textFromValue(value()));
}

QValidator::State NumberBox::validate(QString& text, int&) const {
  if (!specialValueText().isEmpty() && text == specialValueText()) return QValidator::Acceptable;
  const Read r = readNumber(bare(text, prefix(), suffix()));
  if (r.kind == Reading::Invalid) return QValidator::Invalid;
  if (r.kind == Reading::Partial || (whole_ && r.value != std::round(r.value))) return QValidator::Intermediate;
  return r.value >= minimum() && r.value <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
}

double NumberBox::valueFromText(const QString& text) const {
  if (!specialValueText().isEmpty() && text == specialValueText()) return minimum();
  // Return in a box not edited re-reads its text: the value held (20π s, shown "62.832 s") stays.
  if (bare(text, prefix(), suffix()) == textFromValue(value())) return value();
  const Read r = readNumber(bare(text, prefix(), suffix()));
  return r.kind == Reading::Number ? r.value : value();
}

QString NumberBox::textFromValue(double v) const {
  // Fixed decimals while they show four significant digits; beyond, the shortest text that reads
  // back to the value ("5e-05", "1e+08"): never a 0.00000 for a value that is not zero.
  const double a = std::abs(v);
  if (v == 0.0 || (a >= std::pow(10.0, 3 - shown_decimals_) && a < 1e7)) return QString::number(v, 'f', shown_decimals_);
  return shown(v);
}

void NumberBox::paintEvent(QPaintEvent* event) {
  // A value set from elsewhere (a case loaded, an undo; Qt updates the text with its signals
  // blocked) ends the refusal: its mark would name a value the box no longer keeps.
  if (!refusal_.isEmpty() && value() != kept_) {
    refusal_.clear();
    mark(this, lineEdit(), refusal_, tip_);
  }
  QDoubleSpinBox::paintEvent(event);
}

void NumberBox::keyPressEvent(QKeyEvent* event) {
  QDoubleSpinBox::keyPressEvent(event);  // Return: interprets the text and ends the edit
  if ((event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) && !refusal_.isEmpty()) event->accept();
}

void NumberBox::fixup(QString& input) const {
  if (specialValueText().isEmpty() || input != specialValueText()) refused_text_ = input;
}

namespace {
/// The width Qt's spin box measures; an end of the range that is no end (a box of any number, up
/// to ±DBL_MAX) is measured as 100: the box grows with its dock, and scrolls a longer text.
QSize measured(const NumberBox& box, const QString& fixed, int height, const QStyleOptionSpinBox& option) {
  const QFontMetrics metrics(box.fontMetrics());
  const auto ordinary = [](double end) { return std::abs(end) < 1e15 ? end : std::copysign(100.0, end); };
  int width = 0;
  for (const double v : {ordinary(box.minimum()), ordinary(box.maximum())})
    width = std::max(width, metrics.horizontalAdvance(box.textFromValue(v).left(18) + fixed));
  if (!box.specialValueText().isEmpty()) width = std::max(width, metrics.horizontalAdvance(box.specialValueText()));
  const QSize content(width + 2, height);  // + 2: the cursor's room, as Qt's
  return box.style()->sizeFromContents(QStyle::CT_SpinBox, &option, content, &box).expandedTo(QApplication::globalStrut());
}
}  // namespace

QSize NumberBox::sizeHint() const {
  ensurePolished();
  QStyleOptionSpinBox option;
  initStyleOption(&option);
  return measured(*this, prefix() + suffix() + ' ', lineEdit()->sizeHint().height(), option);
}

QSize NumberBox::minimumSizeHint() const {
  ensurePolished();
  QStyleOptionSpinBox option;
  initStyleOption(&option);
  return measured(*this, prefix() + ' ', lineEdit()->minimumSizeHint().height(), option);  // as Qt's: no suffix
}

void NumberBox::finishEdit() {
  const QString bounds = expected_.isEmpty() ? shown(minimum()) + " … " + shown(maximum()) + suffix() : QString();
  const QString range = (expected_.isEmpty() ? (whole_ ? "a whole number " : "a number ") + bounds : expected_) +
                        // How a number is spelled, in examples the range itself takes (no "-3" for a box of
                        // positive numbers).
                        (whole_ ? " (e.g. 50 or 1e3)" : minimum() < 0.0 ? " (e.g. 0.5, -3 or 5e-5)" : " (e.g. 0.5, 20 or 5e-5)");
  const QString why = endEdit(this, lineEdit(), refused_text_, refusal_, tip_, range, textFromValue(value()) + suffix());
  kept_ = value();
  if (!why.isEmpty()) Q_EMIT refused(why);
}

void setShownDecimals(QDoubleSpinBox* box, int decimals) {
  if (auto* number = qobject_cast<NumberBox*>(box))
    number->setShownDecimals(decimals);
  else
    box->setDecimals(decimals);
}

void setParameterRange(NumberBox* box, const ParameterInfo& info, const QString& tip) {
  const ValueRange& r = info.range;
  box->setRange(std::isfinite(r.lower) ? r.lower : -DBL_MAX, std::isfinite(r.upper) ? r.upper : DBL_MAX);
  box->setWholeNumbers(r.whole);
  const QString unit = info.unit.empty() || info.unit == "-" ? QString() : " " + QString::fromStdString(info.unit);
  box->setExpected(QString::fromStdString(r.text()) + (std::isfinite(r.lower) || std::isfinite(r.upper) ? unit : QString()));
  const QString key = QString::fromStdString(info.key);
  box->setHelp(tip + "\n" + (tip.contains(key) ? QString("takes ") : key + ": ") + QString::fromStdString(r.text()));
}

IntegerBox::IntegerBox(QWidget* parent) : QSpinBox(parent) {
  setKeyboardTracking(false);  // as NumberBox's: "2.5" would keep the 2 on the way
  connect(this, &QAbstractSpinBox::editingFinished, this, &IntegerBox::finishEdit);
  connect(lineEdit(), &QLineEdit::textEdited, this, [this] { refused_text_.clear(); });

}

QValidator::State IntegerBox::validate(QString& text, int&) const {
  if (!specialValueText().isEmpty() && text == specialValueText()) return QValidator::Acceptable;  // "all cores", "off"
  const Read r = readNumber(bare(text, prefix(), suffix()));
  if (r.kind == Reading::Invalid) return QValidator::Invalid;
  if (r.kind == Reading::Partial || r.value != std::round(r.value)) return QValidator::Intermediate;
  return r.value >= minimum() && r.value <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
}

int IntegerBox::valueFromText(const QString& text) const {
  if (!specialValueText().isEmpty() && text == specialValueText()) return minimum();
  const Read r = readNumber(bare(text, prefix(), suffix()));
  if (r.kind != Reading::Number || !(r.value >= minimum() && r.value <= maximum())) return value();
  return static_cast<int>(std::lround(r.value));
}

QString IntegerBox::textFromValue(int v) const { return QString::number(v); }

void IntegerBox::paintEvent(QPaintEvent* event) {
  if (!refusal_.isEmpty() && value() != kept_) {  // as NumberBox's
    refusal_.clear();
    mark(this, lineEdit(), refusal_, tip_);
  }
  QSpinBox::paintEvent(event);
}

void IntegerBox::keyPressEvent(QKeyEvent* event) {
  QSpinBox::keyPressEvent(event);
  if ((event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) && !refusal_.isEmpty()) event->accept();
}

void IntegerBox::fixup(QString& input) const {
  if (specialValueText().isEmpty() || input != specialValueText()) refused_text_ = input;
}

void IntegerBox::finishEdit() {
  const QString range = "a whole number " + QString::number(minimum()) + " … " + QString::number(maximum()) + suffix() +
                        " (e.g. 50 or 1e3)";
  const QString why = endEdit(this, lineEdit(), refused_text_, refusal_, tip_, range, QString::number(value()) + suffix());
  kept_ = value();
  if (!why.isEmpty()) Q_EMIT refused(why);
}

}  // namespace wmr::ui
