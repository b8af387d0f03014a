// The tuning panel offers every optimiser of the registry with its own options, and a polish; it
// hands a request back exactly as it was given, and writes only the options that differ from
// their defaults (so a request of the paper's PSO stays as it was).
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSpinBox>

#include "panels/pso_panel.hpp"
#include "tuning/optimisers.hpp"

namespace wmr::ui {
namespace {

TEST(PsoPanelTest, TheDefaultIsThePapersPsoWithoutPolish) {
  PsoPanel panel({"circle-1"});
  const TuningRequest r = panel.request();
  EXPECT_EQ(r.optimiser, "pso");
  EXPECT_TRUE(r.optimiser_options.empty());
  EXPECT_FALSE(r.polish.on());
  EXPECT_EQ(r.pso, TuningRequest{}.pso);
  EXPECT_EQ(panel.optimiserBox()->count(), static_cast<int>(optimisers().size()));
  EXPECT_TRUE(panel.optionBoxes().empty());
  EXPECT_FALSE(panel.polishShareBox()->isEnabled());
}

TEST(PsoPanelTest, ARequestOfAnotherOptimiserComesBackAsItWasGiven) {
  PsoPanel panel({"circle-1"});
  TuningRequest r;
  r.optimiser = "de";
  r.optimiser_options = {{"CR", 0.5}, {"members", 30}};
  r.polish.method = "sbplx";
  r.polish.share = 0.35;
  r.polish.initial_step = 0.125;
  panel.setRequest(r);
  const TuningRequest back = panel.request();
  EXPECT_EQ(back.optimiser, "de");
  EXPECT_EQ(back.optimiser_options, r.optimiser_options);
  EXPECT_EQ(back.polish, r.polish);
  ASSERT_EQ(panel.optionBoxes().size(), optimiserNamed("de", "test").options.size());
  EXPECT_EQ(panel.optionBoxes()[0]->value(), 30);  // members
  EXPECT_EQ(panel.optionBoxes()[1]->value(), 2500);  // evaluations: the default
  EXPECT_FALSE(panel.particlesBox()->isEnabled());
  EXPECT_FALSE(panel.presetBox()->isEnabled());
  EXPECT_TRUE(panel.polishShareBox()->isEnabled());
  EXPECT_EQ(panel.startButton()->text(), "Start de");
}

TEST(PsoPanelTest, ChoosingAnOptimiserShowsItsOptionsAndAnEditIsRead) {
  PsoPanel panel({"circle-1"});
  int changed = 0;
  QObject::connect(&panel, &PsoPanel::settingsChanged, [&] { ++changed; });
  panel.optimiserBox()->setCurrentText("cmaes");
  EXPECT_GE(changed, 1);
  ASSERT_EQ(panel.optionBoxes().size(), 3u);  // members, evaluations, sigma0
  EXPECT_EQ(panel.optionBoxes()[2]->value(), 0.5);
  panel.optionBoxes()[2]->setValue(0.25);
  EXPECT_EQ(panel.request().optimiser_options, (OptionValues{{"sigma0", 0.25}}));
  EXPECT_NO_THROW(validateOptimiserChoice(panel.request()));
  panel.setRunning(true);
  EXPECT_FALSE(panel.optimiserBox()->isEnabled());
  EXPECT_FALSE(panel.optionBoxes()[2]->isEnabled());
  panel.setRunning(false);
  EXPECT_TRUE(panel.optionBoxes()[2]->isEnabled());
  EXPECT_FALSE(panel.particlesBox()->isEnabled());
}

TEST(PsoPanelTest, ValuesTheBoxesShowRoundedComeBackAsGivenAndEditsSurviveASwitch) {
  PsoPanel panel({"circle-1"});
  TuningRequest r;
  r.optimiser = "cmaes";
  r.optimiser_options = {{"sigma0", 5e-5}};
  r.polish.method = "bobyqa";
  r.polish.share = 0.12345;
  panel.setRequest(r);
  EXPECT_EQ(panel.request().optimiser_options, r.optimiser_options);
  EXPECT_EQ(panel.request().polish.share, 0.12345);
  EXPECT_EQ(panel.optionBoxes()[2]->minimum(), 1e-6);  // the spec's, not rounded to 0
  panel.polishShareBox()->setValue(0.97);  // the command line's range, not 0.95
  EXPECT_EQ(panel.request().polish.share, 0.97);
  // Edits of one optimiser survive a look at another.
  panel.optionBoxes()[2]->setValue(0.3);
  panel.optimiserBox()->setCurrentText("de");
  panel.optionBoxes()[2]->setValue(0.4);  // F
  panel.optimiserBox()->setCurrentText("pso");
  panel.optimiserBox()->setCurrentText("cmaes");
  EXPECT_EQ(panel.request().optimiser_options, (OptionValues{{"sigma0", 0.3}}));
  panel.optimiserBox()->setCurrentText("de");
  EXPECT_EQ(panel.request().optimiser_options, (OptionValues{{"F", 0.4}}));
}

}  // namespace
}  // namespace wmr::ui
