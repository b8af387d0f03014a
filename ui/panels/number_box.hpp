#pragma once
// The window's number boxes: a QDoubleSpinBox or QSpinBox that reads a number as a person types
// it, scientific notation included ("5e-5", "4e-1", "1e3"), and holds exactly the number typed.
// Qt's own boxes refuse the keystroke 'e' in silence, so that "5e-5" became 55 (issue 27). A text
// that is no number of the box (beyond its range, not whole for a count, beyond a double) is never
// read as another: the box keeps its value, turns red, and says why in its tooltip and in the
// window's status bar, until a value is taken.

#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QString>

namespace wmr {
struct ParameterInfo;
}

namespace wmr::ui {

class NumberBox : public QDoubleSpinBox {
  Q_OBJECT
 public:
  explicit NumberBox(QWidget* parent = nullptr);
  /// The decimals shown for a value of ordinary size; the value itself is held as typed (a
  /// QDoubleSpinBox rounds it to its decimals, which are set to a double's whole range here).
  void setShownDecimals(int decimals);
  int shownDecimals() const { return shown_decimals_; }
  /// Only whole numbers (an optimiser's count held as a double): "2.5" is refused.
  void setWholeNumbers(bool whole) { whole_ = whole; }
  /// The last text refused, with why ("" when the last edit was taken).
  const QString& refusal() const { return refusal_; }
  /// What a refusal says the box takes ("a number > 0"); empty: its minimum … maximum.
  void setExpected(const QString& expected) { expected_ = expected; }
  /// The box's own tooltip: shown as it is, or under the refusal while the box is marked.
  void setHelp(const QString& help);
  /// As Qt's, but an end of the range that is no end is measured as 100: Qt measures the texts of
  /// the minimum and maximum, and a box that takes any number (±DBL_MAX) would be as wide as
  /// "-1.797693134862316e+308".
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

  QValidator::State validate(QString& text, int& pos) const override;
  double valueFromText(const QString& text) const override;
  QString textFromValue(double value) const override;
  void fixup(QString& input) const override;

 Q_SIGNALS:
  void refused(const QString& why);

 protected:
  /// Return on a refused text is taken here: a dialog's default button would accept the old value.
  void keyPressEvent(QKeyEvent* event) override;
  void paintEvent(QPaintEvent* event) override;

 private:
  void finishEdit();
  double kept_ = 0.0;  ///< the value kept at the last refusal
  int shown_decimals_ = 2;
  bool whole_ = false;
  mutable QString refused_text_;
  QString refusal_;
  QString tip_;
  QString expected_;
};

class IntegerBox : public QSpinBox {
  Q_OBJECT
 public:
  explicit IntegerBox(QWidget* parent = nullptr);
  const QString& refusal() const { return refusal_; }

  QValidator::State validate(QString& text, int& pos) const override;
  int valueFromText(const QString& text) const override;
  QString textFromValue(int value) const override;
  void fixup(QString& input) const override;

 Q_SIGNALS:
  void refused(const QString& why);

 protected:
  void keyPressEvent(QKeyEvent* event) override;  ///< as NumberBox's
  void paintEvent(QPaintEvent* event) override;

 private:
  void finishEdit();
  int kept_ = 0;
  mutable QString refused_text_;
  QString refusal_;
  QString tip_;
};

/// A NumberBox's shown decimals, or another box's decimals.
void setShownDecimals(QDoubleSpinBox* box, int decimals);

/// A box for the number `info` describes (scenario/parameter_paths.hpp): it takes the closed hull
/// of the number's range (an open end, such as a mass of 0, is taken as typed and refused by the
/// run, naming the key), whole numbers only for a count, and its tooltip is `tip` with the key and
/// the range. Nothing outside the range can be typed, and nothing inside it is clamped.
void setParameterRange(NumberBox* box, const ParameterInfo& info, const QString& tip);

}  // namespace wmr::ui
