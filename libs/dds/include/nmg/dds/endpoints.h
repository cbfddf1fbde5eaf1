#pragma once
// Typed writers and readers over the generated IDL types. Each knows how many
// peers it must match before the run may start, and the writer stamps the
// common header (sender, sequence number, tick, simulated time).
#include <cstdint>
#include <string>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDescription.hpp>

#include "nmg.h"
#include "nmg/core/process_id.h"
#include "nmg/core/sim_time.h"
#include "nmg/dds/writer_owner.h"

namespace nmg::dds {

namespace fdds = eprosima::fastdds::dds;

template <class T>
concept HasHeader = requires(T t) { t.header(); };

template <class T>
class Writer {
 public:
  Writer() = default;
  Writer(fdds::DataWriter* w, ProcessId self, int expected_readers, std::int64_t period_ns)
      : writer_(w), self_(self), expected_(expected_readers), period_ns_(period_ns) {}

  bool valid() const { return writer_ != nullptr; }
  int matched() const {
    fdds::PublicationMatchedStatus st;
    writer_->get_publication_matched_status(st);
    return st.current_count;
  }
  bool ready() const { return matched() >= expected_; }
  int expected() const { return expected_; }
  std::string topic() const { return writer_->get_topic()->get_name(); }

  // Stamps the header for tick k (at its live-set version) and writes.
  bool publish(T& sample, Tick k, std::uint32_t version = 0) {
    if constexpr (HasHeader<T>) {
      auto& h = sample.header();
      h.sender_role(static_cast<nmg::msg::Role>(self_.role));
      h.sender_id(self_.id);
      h.seq(++seq_);
      h.tick(k);
      h.sim_time_ns(k * period_ns_);
      h.version(version);
    }
    return writer_->write(&sample);
  }
  fdds::DataWriter* raw() const { return writer_; }

 private:
  fdds::DataWriter* writer_ = nullptr;
  ProcessId self_;
  int expected_ = 0;
  std::int64_t period_ns_ = 1;
  std::uint64_t seq_ = 0;
};

template <class T>
class Reader {
 public:
  Reader() = default;
  // Readers are polled, or call a listener: no read conditions, which Fast
  // DDS would update at every sample.
  Reader(fdds::DataReader* r, int expected_writers) : reader_(r), expected_(expected_writers) {}

  bool valid() const { return reader_ != nullptr; }
  int matched() const {
    fdds::SubscriptionMatchedStatus st;
    reader_->get_subscription_matched_status(st);
    return st.current_count;
  }
  bool ready() const { return matched() >= expected_; }
  int expected() const { return expected_; }
  std::string topic() const { return reader_->get_topicdescription()->get_name(); }

  // From now on only the owner's writer counts (writer_owner.h).
  void only_from(OwnerCheck check) { owner_ = std::move(check); }
  const OwnerCheck& owner_check() const { return owner_; }

  // Takes every sample waiting, in arrival order; samples of a writer other
  // than the owner are dropped (and the writer reported once).
  template <class F>
  int take_all(F&& on_sample) {
    int n = 0;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && owner_.accepts(info.sample_identity.writer_guid())) {
        on_sample(scratch_, info);
        ++n;
      }
    }
    return n;
  }
  fdds::DataReader* raw() const { return reader_; }

 private:
  fdds::DataReader* reader_ = nullptr;
  int expected_ = 0;
  OwnerCheck owner_;
  T scratch_;
};

}  // namespace nmg::dds
