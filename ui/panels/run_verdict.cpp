#include "panels/run_verdict.hpp"

#include <QStringList>

#include "common/value_check.hpp"

namespace wmr::ui {

RunVerdict runVerdict(const CaseRun& run) {
  const RunSummary& r = run.summary;
  const bool ok = r.status == RunStatus::Ok;
  RunVerdict v;
  v.status_line = QString::fromStdString(run.scenario.name + " · " + run.scenario.controllerName()) + " · ";
  if (ok)
    v.status_line += QString("ok · MSE x %1, y %2, θ %3 · ITAE %4")
                         .arg(QString::fromStdString(formatScientific(r.metrics.mse_x)),
                              QString::fromStdString(formatScientific(r.metrics.mse_y)),
                              QString::fromStdString(formatScientific(r.metrics.mse_theta)),
                              QString::fromStdString(formatScientific(r.metrics.itae)));
  else
    v.status_line += QString("DIVERGED at t = %1 s: these gains do not track the reference")
                         .arg(r.diverged_at_s.value_or(0.0), 0, 'f', 2);
  if (!run.reference_beyond_drive.empty())
    v.status_line += QString(" · the reference asks more than the drive's wheel speed at %1 samples (red on the trajectory)")
                         .arg(run.reference_beyond_drive.size());
  // Beside the status, in the colour of their weight: what an "ok" alone would hide.
  v.html = ok ? QString("ok") : QString("<b style=\"color:#c0392b\">diverged</b>");
  QStringList said;
  for (const RunRemark& remark : runRemarks(run)) {
    said << QString::fromStdString(remark.text);
    const QString words = QString::fromStdString(remark.brief).toHtmlEscaped();
    v.html += " · " + (remark.weight == RemarkWeight::Severe    ? "<b style=\"color:#c0392b\">" + words + "</b>"
                       : remark.weight == RemarkWeight::Warning ? "<span style=\"color:#b9770e\">" + words + "</span>"
                                                                : words);
  }
  v.tooltip = (ok ? QString("ok") : QString("diverged")) + (said.isEmpty() ? "" : " · ") + said.join(" · ") +
              "\n\nAmber: beyond 3 times the reference's peak, or 2 % saturation; red: beyond 10 times, or 20 % "
              "saturation. An \"ok\" run can still ask what no robot gives.";
  return v;
}

}  // namespace wmr::ui
