#pragma once
// What the window says of the run on screen: the status bar's line (the case, the controller, ok
// with the MSE and ITAE or DIVERGED and when, and where the reference asks more than the drive
// gives) and the lasting verdict beside it (the status and each remark of runRemarks, in the
// colour of its weight, with the whole text in its tooltip). Plain text, no widget.

#include <QString>

#include "scenario/case_run.hpp"

namespace wmr::ui {

struct RunVerdict {
  QString status_line;  ///< the status bar's message
  QString html;         ///< the verdict label's rich text
  QString tooltip;      ///< the verdict label's tooltip: every remark whole, and what the colours mean
};

RunVerdict runVerdict(const CaseRun& run);

}  // namespace wmr::ui
