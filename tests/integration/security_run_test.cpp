// Secure runs (docs/security.md): participants outside the run's CA are
// never admitted and change nothing; with security off, the same intruder's
// samples do reach the run's readers (so the secure test can fail).
#include <gtest/gtest.h>

#include <filesystem>

#include "intruder_process.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg_process.h"
#include "security_material.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// 30 s of stand-in dynamics: the intruders, started at tick 100, have several
// wall seconds to be discovered, to authenticate if they can, and to write.
std::string short_scenario(const std::string& name, bool secure) {
  return scenario_extending(source_path("configs/standin_7mg.yaml"), name,
                            std::string("time: {duration_s: 30.0}\n") + (secure ? "security: {enabled: true}\n" : ""));
}

// The marker: an Omega no controller sends, 999 rad/s on agent 3's consensus topic.
const std::vector<std::string> kMarker{"3", "999", "1.0", "consensus"};

void expect_same_results(const std::string& dds, const std::string& ref) {
  for (const std::string p : {"plant", "agent1", "agent2", "agent3", "agent4", "agent5", "agent6", "agent7"}) {
    EXPECT_EQ(first_difference(dds + "/" + p + ".csv", ref + "/" + p + ".csv"), "") << p << ".csv";
  }
}

TEST(SecureRun, ParticipantsWithoutTheRunsCaAreNeverAdmittedAndChangeNothing) {
  const std::string scenario = short_scenario("secure.yaml", true);
  const std::string dds = fresh_dir("secure_dds"), ref = fresh_dir("secure_ref"), other = fresh_dir("other_ca");
  std::string unauthenticated, foreign, insider;
  {
    NmgProcess nmg({"run", scenario, "--out", dds, "--quiet"});
    const int domain = wait_for_domain(dds, 30s);
    ASSERT_GE(domain, 0);
    ASSERT_TRUE(wait_for_tick(dds, 100, 90s));
    // An identity of the same name, with its permissions and governance, from another CA.
    const launcher::SecurityMaterial other_ca(other + "/security", load_scenario(scenario), domain);
    Intruder a(domain, kMarker, other + "/unauthenticated.txt");
    std::vector<std::string> as_foreign = kMarker;
    as_foreign.insert(as_foreign.end(), {other_ca.dir(), "agent3"});
    Intruder b(domain, as_foreign, other + "/foreign.txt");
    // Control: agent 3's identity of the run's own CA, only listening (writing
    // would change the run), is admitted to agent 3's measurement.
    Intruder c(domain, {"3", "0", "0", "listen", dds + "/security", "agent3"}, other + "/insider.txt");
    const Finished f = nmg.wait(120s);
    unauthenticated = a.stop();
    foreign = b.stop();
    insider = c.stop();
    ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  }
  const IntruderReport ra = parse_intruder_report(unauthenticated), rb = parse_intruder_report(foreign),
                       rc = parse_intruder_report(insider);
  // Both wrote the marker, no reader of the run ever matched them, nor did
  // they match the plant's measurement writer.
  EXPECT_GT(ra.wrote, 0) << unauthenticated;
  EXPECT_EQ(ra.matched, 0) << unauthenticated;
  EXPECT_EQ(ra.read, 0) << unauthenticated;
  EXPECT_GT(rb.wrote, 0) << foreign;
  EXPECT_EQ(rb.matched, 0) << foreign;
  EXPECT_EQ(rb.read, 0) << foreign;
  EXPECT_EQ(rc.read, 1) << insider;
  // Keys are gone with the run; the public record stays.
  EXPECT_FALSE(fs::exists(dds + "/security/private"));
  EXPECT_TRUE(fs::exists(dds + "/security/agent3.permissions.p7s"));
  // The same run without security and without intruders, in one process.
  ASSERT_EQ(run_nmg({"run", short_scenario("plain.yaml", false), "--out", ref, "--in-process", "--quiet"}).exit_code,
            0);
  expect_same_results(dds, ref);
}

TEST(SecureRun, WithSecurityOffTheSameIntruderIsReceived) {
  const std::string scenario = short_scenario("plain_intruded.yaml", false);
  const std::string dds = fresh_dir("plain_intruded");
  std::string report_text;
  {
    NmgProcess nmg({"run", scenario, "--out", dds, "--quiet"});
    const int domain = wait_for_domain(dds, 30s);
    ASSERT_GE(domain, 0);
    ASSERT_TRUE(wait_for_tick(dds, 100, 60s));
    Intruder a(domain, kMarker, dds + "/../plain_intruder.txt");
    const Finished f = nmg.wait(120s);
    report_text = a.stop();
    ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  }
  const IntruderReport r = parse_intruder_report(report_text);
  EXPECT_GT(r.wrote, 0) << report_text;
  EXPECT_GT(r.matched, 0) << report_text;  // agent 3's neighbours' readers took it in...
  EXPECT_EQ(r.read, 1) << report_text;
  // ...and the owner check (writer_owner.h) dropped and reported it.
  const std::string events = read_text(dds + "/events.csv");
  EXPECT_NE(events.find(",foreign_writer,nmg/consensus/3 writer"), std::string::npos) << events;
}

}  // namespace
}  // namespace nmg::test
