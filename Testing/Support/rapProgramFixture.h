// A GoogleTest fixture that runs rap-illusion (RAP_ILLUSION_EXE, defined by
// the test target) in a fresh scratch folder and checks bad input's contract:
// exit status, exactly one line "rap-illusion: <stage>: ...", and no file
// left behind.
#ifndef rapProgramFixture_h
#define rapProgramFixture_h

#include <gtest/gtest.h>

#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

namespace rap
{
namespace test
{

struct ProgramResult
{
  int Status = -1;
  std::string Out;
  std::string Err;
};

// Resource limits for one run, in bytes (-1: none): a file size limit makes
// writes fail as on a full disk (SIGXFSZ ignored, write() gets EFBIG).
struct ProgramLimits
{
  long long FileSize = -1;
  long long AddressSpace = -1;
};

class ProgramTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    char pattern[] = "/tmp/rap-illusion-test-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    this->Dir = pattern;
  }
  void TearDown() override
  {
    vtksys::SystemTools::RemoveADirectory(this->Dir);
    vtksys::SystemTools::RemoveFile(this->Dir + ".stdout");
    vtksys::SystemTools::RemoveFile(this->Dir + ".stderr");
  }

  static std::string ReadFile(const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  bool Exists(const std::string& name) const
  {
    return vtksys::SystemTools::FileExists(this->Dir + "/" + name);
  }

  // Every entry of the scratch folder (hidden temporaries included).
  std::set<std::string> Files() const
  {
    vtksys::Directory dir;
    dir.Load(this->Dir);
    std::set<std::string> names;
    for (unsigned long i = 0; i < dir.GetNumberOfFiles(); ++i)
    {
      const std::string name = dir.GetFile(i);
      if (name != "." && name != "..")
      {
        names.insert(name);
      }
    }
    return names;
  }

  // Runs the program in the scratch folder, under limits.
  ProgramResult Run(const std::string& args, const ProgramLimits& limits = ProgramLimits())
  {
    const std::string out = this->Dir + ".stdout", err = this->Dir + ".stderr";
    const std::string command = "cd '" + this->Dir + "' && exec '" RAP_ILLUSION_EXE "' " + args +
      " > '" + out + "' 2> '" + err + "'";
    const pid_t child = fork();
    if (child == 0)
    {
      std::signal(SIGXFSZ, SIG_IGN);
      const std::pair<int, long long> wanted[2] = { { RLIMIT_FSIZE, limits.FileSize },
        { RLIMIT_AS, limits.AddressSpace } };
      for (const auto& limit : wanted)
      {
        const rlimit value = { static_cast<rlim_t>(limit.second),
          static_cast<rlim_t>(limit.second) };
        if (limit.second >= 0 && setrlimit(limit.first, &value) != 0)
        {
          _exit(126);
        }
      }
      execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    int raw = 0;
    EXPECT_GT(child, 0);
    EXPECT_EQ(waitpid(child, &raw, 0), child);
    ProgramResult r;
    r.Status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.Out = ReadFile(out);
    r.Err = ReadFile(err);
    return r;
  }

  // Bad input: the status (not a crash), exactly one line on stderr that
  // names the stage and holds phrase, and the folder as it was before.
  void ExpectCleanFailure(const std::string& args, const std::string& stage,
    const std::string& phrase, int status = 1, const ProgramLimits& limits = ProgramLimits())
  {
    const std::set<std::string> before = this->Files();
    const ProgramResult r = this->Run("-q " + args, limits);
    EXPECT_EQ(r.Status, status) << args << "\n" << r.Err;
    EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << args << "\n" << r.Err;
    EXPECT_EQ(r.Err.rfind("rap-illusion: " + stage + ": ", 0), 0u) << args << "\n" << r.Err;
    EXPECT_NE(r.Err.find(phrase), std::string::npos) << args << "\n" << r.Err;
    EXPECT_EQ(this->Files(), before) << args << ": files were left behind";
  }

  std::string Dir;
};

} // namespace test
} // namespace rap

#endif
