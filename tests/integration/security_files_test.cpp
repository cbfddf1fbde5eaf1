// A secure run's files and permissions, checked on participants of this test
// process (docs/security.md): each process may open exactly its own topics, a
// certificate goes only with its own permissions, and a tampered signed
// document is refused by name, in this process and in a node's. Each refusal
// has its control: the same step with the untouched files succeeds.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

#include "domain_lock.h"
#include "nmg/core/input_error.h"
#include "nmg/dds/dds_context.h"
#include "nmg/dds/topics.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/wiring.h"
#include "nmg_process.h"
#include "nmgPubSubTypes.h"
#include "security_material.h"

namespace nmg::test {
namespace {

using dds::QosClass;

class SecurityFiles : public ::testing::Test {
 protected:
  SecurityFiles()
      : scenario_(load_scenario(source_path("configs/standin_7mg.yaml"))),
        lock_(launcher::DomainLock::acquire(std::nullopt)),
        material_(fresh_dir("security_files") + "/security", scenario_, lock_.id()) {}

  dds::ParticipantSpec spec(ProcessId who, const dds::SecurityFiles& files) const {
    const Wiring w = make_wiring(scenario_);
    return {lock_.id(), who, w.participant_index(who), w.discovery_range(), scenario_.time.control_period_ns,
            std::nullopt, files, std::nullopt};
  }

  Scenario scenario_;
  launcher::DomainLock lock_;
  launcher::SecurityMaterial material_;
};

const ProcessId kAgent3{Role::Agent, 3}, kAgent5{Role::Agent, 5};

TEST_F(SecurityFiles, Agent3MayWriteOnlyItsOwnTopicsAndReadOnlyWhatTheSchemeGivesIt) {
  dds::DdsContext ctx(spec(kAgent3, material_.files_of(kAgent3)), scenario_.dds);
  // Its own: allowed (the control of every refusal below).
  EXPECT_NO_THROW(ctx.writer<msg::ConsensusPubSubType>(dds::consensus_topic(3), QosClass::TickStream, 0));
  EXPECT_NO_THROW(ctx.writer<msg::CommandPubSubType>(dds::command_topic(3), QosClass::TickStream, 0));
  EXPECT_NO_THROW(ctx.writer<msg::SyncStatusPubSubType>(dds::sync_topic(3), QosClass::TickStream, 0));
  EXPECT_NO_THROW(ctx.reader<msg::MeasurementPubSubType>(dds::measurement_topic(3), QosClass::TickStream, 0));
  // Agent 3's identity cannot publish as agent 5, nor as the plant.
  EXPECT_THROW(ctx.writer<msg::ConsensusPubSubType>(dds::consensus_topic(5), QosClass::TickStream, 0),
               std::runtime_error);
  EXPECT_THROW(ctx.writer<msg::CommandPubSubType>(dds::command_topic(5), QosClass::TickStream, 0), std::runtime_error);
  EXPECT_THROW(ctx.writer<msg::SyncStatusPubSubType>(dds::sync_topic(5), QosClass::TickStream, 0), std::runtime_error);
  EXPECT_THROW(ctx.writer<msg::ClockPubSubType>(dds::kClockTopic, QosClass::TickStream, 0), std::runtime_error);
  EXPECT_THROW(ctx.writer<msg::MeasurementPubSubType>(dds::measurement_topic(3), QosClass::TickStream, 0),
               std::runtime_error);
  EXPECT_THROW(ctx.writer<msg::BreakerCommandPubSubType>(dds::breaker_command_topic(1), QosClass::TickStream, 0),
               std::runtime_error);
  // Nor read another agent's measurement.
  EXPECT_THROW(ctx.reader<msg::MeasurementPubSubType>(dds::measurement_topic(5), QosClass::TickStream, 0),
               std::runtime_error);
}

TEST_F(SecurityFiles, ARelayMayWriteOnlyItsBreakersCommand) {
  const ProcessId relay1{Role::Relay, 1};
  dds::DdsContext ctx(spec(relay1, material_.files_of(relay1)), scenario_.dds);
  EXPECT_NO_THROW(ctx.writer<msg::BreakerCommandPubSubType>(dds::breaker_command_topic(1), QosClass::TickStream, 0));
  EXPECT_THROW(ctx.writer<msg::BreakerCommandPubSubType>(dds::breaker_command_topic(2), QosClass::TickStream, 0),
               std::runtime_error);
  EXPECT_THROW(ctx.writer<msg::CommandPubSubType>(dds::command_topic(1), QosClass::TickStream, 0), std::runtime_error);
}

TEST_F(SecurityFiles, Agent3sCertificateWithAgent5sPermissionsIsRefused) {
  // Control: agent 5's own pair makes a participant.
  EXPECT_NO_THROW(dds::DdsContext(spec(kAgent5, material_.files_of(kAgent5)), scenario_.dds));
  dds::SecurityFiles borrowed = material_.files_of(kAgent3);
  borrowed.permissions = material_.files_of(kAgent5).permissions;  // signed, but for CN=agent5
  EXPECT_THROW(dds::DdsContext(spec(kAgent5, borrowed), scenario_.dds), std::runtime_error);
}

// Replaces the first `from` in the file by `to`.
void tamper(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = read_text(path);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << path;
  text.replace(at, from.size(), to);
  std::ofstream(path) << text;
}

// The file a participant of `who` refuses, "" if none.
std::string refused_file(const dds::ParticipantSpec& spec, const DdsConfig& cfg) {
  try {
    dds::DdsContext ctx(spec, cfg);
  } catch (const InputError& e) {
    return e.file();
  }
  return "";
}

TEST_F(SecurityFiles, ATamperedGovernanceOrPermissionsFileIsRefusedByName) {
  const dds::SecurityFiles f = material_.files_of(kAgent3);
  ASSERT_EQ(refused_file(spec(kAgent3, f), scenario_.dds), "");  // control: as made
  // Write access to agent 5's consensus, added to agent 3's grant.
  tamper(f.permissions, "<topic>nmg/consensus/3</topic>", "<topic>nmg/consensus/5</topic>");
  EXPECT_EQ(refused_file(spec(kAgent3, f), scenario_.dds), f.permissions);
  // Data in the clear.
  const dds::SecurityFiles plant = material_.files_of({Role::Plant, 0});
  ASSERT_EQ(refused_file(spec({Role::Plant, 0}, plant), scenario_.dds), "");
  tamper(plant.governance, "<data_protection_kind>ENCRYPT", "<data_protection_kind>NONE");
  EXPECT_EQ(refused_file(spec({Role::Plant, 0}, plant), scenario_.dds), plant.governance);
}

TEST_F(SecurityFiles, ANodeGivenATamperedFileStopsAtStartNamingIt) {
  const dds::SecurityFiles f = material_.files_of(kAgent3);
  tamper(f.permissions, "<topic>nmg/command/3</topic>", "<topic>nmg/command/5</topic>");
  const std::string out = fresh_dir("security_tampered_node"), log = out + "/agent3.log";
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    execl((std::string(NMG_BIN_DIR) + "/ibr_agent").c_str(), "ibr_agent", "--scenario",
          source_path("configs/standin_7mg.yaml").c_str(), "--out", out.c_str(), "--domain",
          std::to_string(lock_.id()).c_str(), "--id", "3", "--security-dir", material_.dir().c_str(), nullptr);
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);  // bad input
  const std::string text = read_text(log);
  EXPECT_NE(text.find(f.permissions), std::string::npos) << text;
  EXPECT_NE(text.find("does not verify"), std::string::npos) << text;
}

}  // namespace
}  // namespace nmg::test
