// The output folder written whole (io/output_folder.hpp): what it takes, what it refuses, and that
// a write replaces an earlier run's set entirely and leaves nothing beside it.

#include "io/output_folder.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace wmr {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> contents(const fs::path& folder) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(folder)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    out[e.path().filename().string()] = s.str();
  }
  return out;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("wmr_output_folder_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  /// Every entry beside the output folder (staging folders would show here).
  std::vector<std::string> siblings() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(root_)) names.push_back(e.path().filename().string());
    return names;
  }
  fs::path root_;
};

TEST_F(OutputFolderTest, ANewFolderHoldsExactlyTheFilesAndTheirManifest) {
  const fs::path out = root_ / "a" / "b" / "out";
  writeOutputFolder(out, {{"report.json", "{}\n"}, {"x.csv", std::string(3u << 20, 'x')}});
  const auto files = contents(out);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files.at("report.json"), "{}\n");
  EXPECT_EQ(files.at("x.csv").size(), 3u << 20);  // written in three 1 MiB chunks
  EXPECT_NE(files.at(kRunManifestName).find("\nreport.json\nx.csv\n"), std::string::npos);
  EXPECT_EQ(siblings(), std::vector<std::string>{"a"});
  EXPECT_EQ(std::distance(fs::directory_iterator(root_ / "a" / "b"), fs::directory_iterator()), 1);
}

TEST_F(OutputFolderTest, ASecondRunReplacesTheWholeSetAndLeavesNothingBeside) {
  const fs::path out = root_ / "out";
  writeOutputFolder(out, {{"report.json", "{\"k1\": 0.3}\n"}, {"circle-1.csv", "old\n"}, {"old-only.png", "png"}});
  writeOutputFolder(out, {{"report.json", "{\"k1\": 0.6}\n"}, {"line-2.csv", "new\n"}});
  const auto files = contents(out);
  EXPECT_EQ(files.size(), 3u);
  EXPECT_EQ(files.at("report.json"), "{\"k1\": 0.6}\n");
  EXPECT_EQ(files.count("circle-1.csv"), 0u);  // the earlier run's files are gone with it
  EXPECT_EQ(files.count("old-only.png"), 0u);
  EXPECT_EQ(files.at("line-2.csv"), "new\n");
  EXPECT_EQ(siblings(), std::vector<std::string>{"out"});
}

TEST_F(OutputFolderTest, AFolderWithAnythingNoRunWroteIsRefusedAndUntouched) {
  const fs::path out = root_ / "out";
  writeOutputFolder(out, {{"report.json", "{}\n"}});
  fs::create_directory(out / "report.md");  // a folder where a report goes
  const auto before = contents(out);
  std::string m = message([&] { writeOutputFolder(out, {{"report.json", "{\"new\": 1}\n"}, {"report.md", "# r\n"}}); });
  EXPECT_NE(m.find("--out: the folder '" + out.string() + "' holds 'report.md' (a folder)"), std::string::npos) << m;
  EXPECT_EQ(contents(out), before);
  fs::remove(out / "report.md");
  std::ofstream(out / "notes.txt") << "mine";  // a user's own file, not in the run's list
  m = message([&] { writeOutputFolder(out, {{"report.json", "{}\n"}}); });
  EXPECT_NE(m.find("holds 'notes.txt' (not in its run's list)"), std::string::npos) << m;
  EXPECT_EQ(contents(out).at("notes.txt"), "mine");
  EXPECT_EQ(siblings(), std::vector<std::string>{"out"});
}

TEST_F(OutputFolderTest, AFolderOfAnEarlierVersionIsTakenByItsFilesAndOthersAreNot) {
  const fs::path out = root_ / "out";
  fs::create_directory(out);
  std::ofstream(out / "report.json") << "{}";
  std::ofstream(out / "circle-1-trajectory.png") << "png";
  std::ofstream(out / "report.md.tmp-12345") << "half";
  writeOutputFolder(out, {{"report.md", "# new\n"}});
  EXPECT_EQ(contents(out).size(), 2u);
  // Files of the kinds a run writes, but no report among them: somebody's data, not a run.
  const fs::path data = root_ / "data";
  fs::create_directory(data);
  std::ofstream(data / "measurements.csv") << "t,x\n";
  const std::string m = message([&] { writeOutputFolder(data, {{"report.json", "{}\n"}}); });
  EXPECT_NE(m.find("holds its files (no report.json or compare.json among them)"), std::string::npos) << m;
  EXPECT_TRUE(fs::exists(data / "measurements.csv"));
}

TEST_F(OutputFolderTest, FilesTheCurrentFolderAndUnwritablePlacesAreNamed) {
  std::ofstream(root_ / "file") << "x";
  EXPECT_NE(message([&] { checkOutputFolder(root_ / "file"); }).find("is a file, not a folder"), std::string::npos);
  EXPECT_NE(message([&] { checkOutputFolder(root_ / "file" / "sub"); })
                .find("cannot create the folder '" + (root_ / "file" / "sub").string() + "' ('" +
                      (root_ / "file").string() + "' is a file)"),
            std::string::npos);
  EXPECT_NE(message([&] { checkOutputFolder("/"); }).find("cannot be an output folder"), std::string::npos);
  const fs::path cwd = fs::current_path();
  fs::current_path(root_);
  const std::string here = message([&] { checkOutputFolder("."); });
  const std::string above = message([&] { checkOutputFolder(".."); });
  fs::current_path(cwd);
  EXPECT_NE(here.find("is the current folder or holds it"), std::string::npos) << here;
  EXPECT_NE(above.find("--out: '..' is the current folder or holds it"), std::string::npos) << above;
  EXPECT_EQ(message([&] { checkOutputFolder(root_ / "new" / "deeper"); }), "");
  EXPECT_FALSE(fs::exists(root_ / "new"));  // a check creates nothing
  if (::geteuid() != 0) {  // root writes anywhere
    fs::create_directory(root_ / "locked");
    fs::permissions(root_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_NE(message([&] { checkOutputFolder(root_ / "locked" / "out"); }).find("cannot write in"), std::string::npos);
    fs::permissions(root_ / "locked", fs::perms::owner_all);
  }
}

TEST_F(OutputFolderTest, AFailedWriteLeavesTheEarlierSetAndNoTemporary) {
  const fs::path out = root_ / "out";
  writeOutputFolder(out, {{"report.json", "{\"run\": 1}\n"}});
  const auto before = contents(out);
  // A name that cannot be a file of the folder fails before anything is staged.
  EXPECT_NE(message([&] { writeOutputFolder(out, {{"a.csv", "1"}, {"a.csv", "2"}}); }).find("'a.csv'"),
            std::string::npos);
  EXPECT_NE(message([&] { writeOutputFolder(out, {{"../escape.csv", "1"}}); }).find("no file name"), std::string::npos);
  EXPECT_EQ(contents(out), before);
  EXPECT_EQ(siblings(), std::vector<std::string>{"out"});
}

TEST_F(OutputFolderTest, AStagingFolderOfADeadRunIsRemovedOnceIdleAndALiveOneIsKept) {
  const fs::path out = root_ / "out";
  // PID 2^22 + 1 is above Linux's largest (pid_max is at most 2^22): never a live process.
  const fs::path dead = stagingSibling(out, "new", (1L << 22) + 1);
  const fs::path fresh_dead = stagingSibling(out, "old", (1L << 22) + 2);
  const fs::path alive = stagingSibling(out, "new", static_cast<long>(::getppid()));
  for (const fs::path& p : {dead, fresh_dead, alive}) {
    fs::create_directory(p);
    std::ofstream(p / "report.json") << "{}";
  }
  const auto old_time = fs::file_time_type::clock::now() - std::chrono::minutes(11);
  for (const fs::path& p : {dead, alive}) {
    fs::last_write_time(p / "report.json", old_time);
    fs::last_write_time(p, old_time);
  }
  writeOutputFolder(out, {{"report.json", "{}\n"}});
  EXPECT_FALSE(fs::exists(dead));       // gone and idle: removed
  EXPECT_TRUE(fs::exists(fresh_dead));  // gone, but touched within ten minutes
  EXPECT_TRUE(fs::exists(alive));       // its process lives
}

TEST_F(OutputFolderTest, AfterAbandoningAProcessWritesNothingMoreAndTheFolderKeepsItsSet) {
  // Abandoning is for good in a process (a signal ends it right after): in a child of its own.
  const fs::path out = root_ / "out";
  writeOutputFolder(out, {{"report.json", "{\"run\": 1}\n"}});
  EXPECT_EXIT(
      {
        abandonOutputWrites();
        const std::string m = message([&] { writeOutputFolder(out, {{"report.json", "{\"run\": 2}\n"}}); });
        std::_Exit(m.find("the run was stopped") != std::string::npos ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
  EXPECT_EQ(contents(out).at("report.json"), "{\"run\": 1}\n");
  EXPECT_EQ(siblings(), std::vector<std::string>{"out"});
}

}  // namespace
}  // namespace wmr
