// The COMTRADE export checked by a reader written from IEEE C37.111-1999
// (section 6 .cfg, section 7 ASCII .dat), independent of the writer.
#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "nmg/results/comtrade_writer.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

using testing::series;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

// Lines must end in CR LF (section 5.1); returns them without it.
std::vector<std::string> crlf_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t eol = text.find("\r\n"); eol != std::string::npos; eol = text.find("\r\n", start)) {
    lines.push_back(text.substr(start, eol - start));
    start = eol + 2;
  }
  EXPECT_EQ(start, text.size()) << "text after the last CR LF";
  return lines;
}

struct CfgAnalog {
  std::string id, unit;
  double a, b;
  long min, max;
};

struct Cfg {
  std::vector<std::string> header;  // station_name, rec_dev_id, rev_year
  std::vector<CfgAnalog> analog;
  std::vector<std::string> digital_ids;
  double lf = 0, samp = 0;
  long nrates = 0, endsamp = 0;
  std::string first_date, trigger_date, ft;
  double timemult = 0;
};

Cfg read_cfg(const std::string& text) {
  const std::vector<std::string> lines = crlf_lines(text);
  Cfg c;
  std::size_t l = 0;
  c.header = split(lines.at(l++), ',');
  const auto counts = split(lines.at(l++), ',');  // TT,##A,##D
  EXPECT_EQ(counts.size(), 3u);
  EXPECT_EQ(counts[1].back(), 'A');
  EXPECT_EQ(counts[2].back(), 'D');
  const long n_a = std::stol(counts[1]), n_d = std::stol(counts[2]);
  EXPECT_EQ(std::stol(counts[0]), n_a + n_d);
  for (long n = 1; n <= n_a; ++n) {  // An,ch_id,ph,ccbm,uu,a,b,skew,min,max,primary,secondary,PS
    const auto f = split(lines.at(l++), ',');
    EXPECT_EQ(f.size(), 13u);
    EXPECT_EQ(std::stol(f[0]), n);
    EXPECT_EQ(f[12], "P");
    c.analog.push_back({f[1], f[4], std::stod(f[5]), std::stod(f[6]), std::stol(f[8]), std::stol(f[9])});
  }
  for (long n = 1; n <= n_d; ++n) {  // Dn,ch_id,ph,ccbm,y
    const auto f = split(lines.at(l++), ',');
    EXPECT_EQ(f.size(), 5u);
    EXPECT_EQ(std::stol(f[0]), n);
    c.digital_ids.push_back(f[1]);
  }
  c.lf = std::stod(lines.at(l++));
  c.nrates = std::stol(lines.at(l++));
  const auto rate = split(lines.at(l++), ',');
  c.samp = std::stod(rate.at(0));
  c.endsamp = std::stol(rate.at(1));
  c.first_date = lines.at(l++);
  c.trigger_date = lines.at(l++);
  c.ft = lines.at(l++);
  c.timemult = std::stod(lines.at(l++));
  EXPECT_EQ(l, lines.size());
  return c;
}

struct Dat {
  std::vector<long> n, timestamp;
  std::vector<std::vector<double>> analog;  // per channel, a * x + b; NaN for 99999
  std::vector<std::vector<int>> digital;
};

Dat read_dat(const std::string& text, const Cfg& cfg) {
  Dat d;
  d.analog.resize(cfg.analog.size());
  d.digital.resize(cfg.digital_ids.size());
  for (const std::string& line : crlf_lines(text)) {
    const auto f = split(line, ',');
    EXPECT_EQ(f.size(), 2 + cfg.analog.size() + cfg.digital_ids.size());
    d.n.push_back(std::stol(f[0]));
    d.timestamp.push_back(std::stol(f[1]));
    for (std::size_t c = 0; c < cfg.analog.size(); ++c) {
      const long x = std::stol(f[2 + c]);
      d.analog[c].push_back(x == 99999 ? std::nan("") : cfg.analog[c].a * static_cast<double>(x) + cfg.analog[c].b);
    }
    for (std::size_t c = 0; c < cfg.digital_ids.size(); ++c) d.digital[c].push_back(std::stoi(f[2 + cfg.analog.size() + c]));
  }
  return d;
}

// Plant rows every 11.1 ms: IBR 1 as the EMT plant records it (a NaN in Q),
// IBR 2 as the stand-in does; breaker 1 closes at tick 2; agent 1 syncs at
// tick 1 and has no row at tick 3; closings.csv flags breaker 1's closing.
RunTables comtrade_run() {
  RunTables t;
  t.plant = series({"ibr1_p_w", "ibr1_q_var", "ibr1_v_peak_v", "ibr1_f_hz", "ibr1_theta_rad", "ibr2_p_w",
                    "ibr2_omega_rad_s", "ibr2_theta_rad", "breakers_closed_mask"},
                   {{250e3, 10e3, 391.9, 60.0, -3.1, 1e5, 376.99, 0.0, 0},
                    {251.234e3, std::nan(""), 392.47, 59.987, 0.25, 1e5, 377.01, 0.0, 0},
                    {-12.5e3, -40e3, 380.0, 60.031, 3.1, 1e5, 376.95, 0.0, 1},
                    {300e3, 5e3, 405.1, 60.002, 1.0, 1e5, 377.0, 0.0, 1}},
                   0.0111);
  t.agents.emplace(1, series({"sync_local", "sync"}, {{1, 0}, {1, 1}, {1, 1}}, 0.0111, "agent1.csv"));
  ClosingRecord closing;  // breaker 1's closing at tick 2, flagged
  closing.breaker_id = 1;
  closing.tick = 2;
  closing.ieee1547_ok = false;
  t.closings.push_back(closing);
  return t;
}

struct Written {
  Cfg cfg;
  Dat dat;
};

Written write_and_read() {
  Scenario s = testing::scenario(2, 1, "NMG, test");
  s.time.control_period_ns = 11'100'000;
  const RunTables t = comtrade_run();
  const ComtradeRecord rec = comtrade_record(t, s, {{1, 0.0222}}, 60.0);
  std::ostringstream cfg, dat;
  write_comtrade_cfg(cfg, rec);
  write_comtrade_dat(dat, rec);
  Written w;
  w.cfg = read_cfg(cfg.str());
  w.dat = read_dat(dat.str(), w.cfg);
  return w;
}

TEST(Comtrade, CfgFollowsThe1999Revision) {
  const Written w = write_and_read();
  ASSERT_EQ(w.cfg.header.size(), 3u);
  EXPECT_EQ(w.cfg.header[0], "NMG  test");  // the comma is a field separator: replaced
  EXPECT_EQ(w.cfg.header[1], "nmg");
  EXPECT_EQ(w.cfg.header[2], "1999");
  EXPECT_EQ(w.cfg.lf, 60.0);
  EXPECT_EQ(w.cfg.nrates, 1);
  EXPECT_NEAR(w.cfg.samp, 1.0 / 0.0111, 1e-9);
  EXPECT_EQ(w.cfg.endsamp, 4);
  const std::regex date(R"(\d\d/\d\d/\d\d\d\d,\d\d:\d\d:\d\d\.\d{6})");
  EXPECT_TRUE(std::regex_match(w.cfg.first_date, date)) << w.cfg.first_date;
  EXPECT_EQ(w.cfg.first_date, "01/01/1970,00:00:00.000000");
  EXPECT_EQ(w.cfg.trigger_date, "01/01/1970,00:00:00.022200");  // the breaker closing
  EXPECT_EQ(w.cfg.ft, "ASCII");
  EXPECT_EQ(w.cfg.timemult, 1.0);
}

TEST(Comtrade, ChannelsAreTheRecordedQuantitiesAndFlags) {
  const Written w = write_and_read();
  std::vector<std::string> ids, units;
  for (const CfgAnalog& a : w.cfg.analog) {
    ids.push_back(a.id);
    units.push_back(a.unit);
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"IBR1 P", "IBR1 f", "IBR1 Q", "IBR1 V", "IBR1 theta", "IBR2 P", "IBR2 f",
                                           "IBR2 theta"}));
  EXPECT_EQ(units, (std::vector<std::string>{"W", "Hz", "var", "V", "rad", "W", "Hz", "rad"}));
  EXPECT_EQ(w.cfg.digital_ids,
            (std::vector<std::string>{"BRK1 closed", "b1_closing_flagged", "IBR1 sync", "IBR1 sync_local"}));
}

TEST(Comtrade, ValuesRebuiltFromTheCfgMatchTheInputWithinOneQuantizationStep) {
  const Written w = write_and_read();
  const RunTables t = comtrade_run();
  const std::vector<std::string> columns = {"ibr1_p_w", "ibr1_f_hz", "ibr1_q_var", "ibr1_v_peak_v",
                                            "ibr1_theta_rad", "ibr2_p_w", "ibr2_omega_rad_s", "ibr2_theta_rad"};
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const CfgAnalog& a = w.cfg.analog[c];
    EXPECT_GE(a.min, -99999);
    EXPECT_LE(a.max, 99999);
    const double factor = columns[c] == "ibr2_omega_rad_s" ? 0.5 / std::numbers::pi : 1.0;
    for (std::size_t r = 0; r < t.plant.row_count(); ++r) {
      const double input = factor * t.plant.at(r, *t.plant.column(columns[c]));
      const double rebuilt = w.dat.analog[c][r];
      if (std::isnan(input)) {
        EXPECT_TRUE(std::isnan(rebuilt)) << columns[c];  // 99999: missing
        continue;
      }
      // Rounding to the nearest integer: half a step, plus the doubles' own rounding.
      EXPECT_NEAR(rebuilt, input, 0.5 * a.a * (1 + 1e-9) + 1e-12 * std::abs(input)) << columns[c] << " row " << r;
    }
  }
  // The scaling keeps resolution: P spans 312.5 kW in 2 * 99998 steps (about 1.6 W each).
  EXPECT_NEAR(w.cfg.analog[0].a, 156.25e3 / 99998, 1e-9);
  EXPECT_EQ(w.cfg.analog[0].min, -99998);
  EXPECT_EQ(w.cfg.analog[0].max, 99998);
}

TEST(Comtrade, ConstantChannelIsExact) {
  const Written w = write_and_read();
  for (double v : w.dat.analog[5]) EXPECT_EQ(v, 1e5);  // ibr2_p_w: a = 1, b = 1e5, x = 0
  for (double v : w.dat.analog[7]) EXPECT_EQ(v, 0.0);
}

TEST(Comtrade, SampleNumbersTimestampsAndDigitalStates) {
  const Written w = write_and_read();
  EXPECT_EQ(w.dat.n, (std::vector<long>{1, 2, 3, 4}));
  EXPECT_EQ(w.dat.timestamp, (std::vector<long>{0, 11100, 22200, 33300}));  // us, timemult 1
  EXPECT_EQ(w.dat.digital[0], (std::vector<int>{0, 0, 1, 1}));  // breaker 1
  EXPECT_EQ(w.dat.digital[1], (std::vector<int>{0, 0, 1, 1}));  // its closing at tick 2 was flagged
  EXPECT_EQ(w.dat.digital[2], (std::vector<int>{0, 1, 1, 0}));  // sync; tick 3 not recorded reads 0
  EXPECT_EQ(w.dat.digital[3], (std::vector<int>{1, 1, 1, 0}));  // sync_local
}

ClosingRecord closing_of(std::uint16_t breaker_id, Tick tick, bool flagged) {
  ClosingRecord c;
  c.breaker_id = breaker_id;
  c.tick = tick;
  c.table1_ok = !flagged;
  c.flags = flagged ? std::vector<std::string>{"table1:slip"} : std::vector<std::string>{};
  return c;
}

// The digital channel of each breaker's closing flag over the given mask rows.
std::vector<std::vector<int>> closing_flag_channels(const std::vector<double>& masks,
                                                    const std::vector<ClosingRecord>& closings) {
  RunTables t;
  std::vector<std::vector<double>> rows;
  for (double m : masks) rows.push_back({m});
  t.plant = series({"breakers_closed_mask"}, rows);
  t.closings = closings;
  const ComtradeRecord rec = comtrade_record(t, testing::scenario(0, 2), {}, 60.0);
  std::vector<std::vector<int>> out;
  for (const ComtradeDigital& d : rec.digital) {
    if (d.id.ends_with("_closing_flagged")) out.push_back(d.values);
  }
  return out;
}

TEST(Comtrade, ClosingFlaggedHoldsFromTheFlaggedClosingUntilTheBreakerOpens) {
  // Breaker 1 closes at tick 2 (flagged), opens at tick 4, closes again at 6 (not flagged).
  // Breaker 2 closes at tick 1, flagged, but the plant row of tick 1 still reads it open;
  // it stays closed to the end.
  const auto ch = closing_flag_channels({0, 0, 1 | 2, 1 | 2, 2, 2, 1 | 2, 1 | 2},
                                        {closing_of(1, 2, true), closing_of(2, 1, true), closing_of(1, 6, false)});
  ASSERT_EQ(ch.size(), 2u);
  EXPECT_EQ(ch[0], (std::vector<int>{0, 0, 1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(ch[1], (std::vector<int>{0, 1, 1, 1, 1, 1, 1, 1}));
}

TEST(Comtrade, ClosingFlaggedIsZeroWithoutClosingRecords) {
  // An old run without closings.csv: the channels exist, all 0.
  const auto ch = closing_flag_channels({0, 1, 1}, {});
  EXPECT_EQ(ch, (std::vector<std::vector<int>>{{0, 0, 0}, {0, 0, 0}}));
}

TEST(Comtrade, IrregularSamplingLeavesTheRateToTheTimestamps) {
  Scenario s = testing::scenario(1, 0);
  RunTables t;
  t.plant = Table("plant.csv", {"tick", "time_s", "ibr1_p_w"}, {{0, 0, 1}, {1, 0.0111, 2}, {3, 0.0333, 3}});
  std::ostringstream cfg;
  write_comtrade_cfg(cfg, comtrade_record(t, s, {}, 60.0));
  const Cfg c = read_cfg(cfg.str());
  EXPECT_EQ(c.nrates, 0);
  EXPECT_EQ(c.samp, 0.0);
  EXPECT_EQ(c.endsamp, 3);
  EXPECT_EQ(c.trigger_date, c.first_date);  // no closing: the first sample
}

TEST(Comtrade, DatesCountSimulatedTimeFromTheEpoch) {
  EXPECT_EQ(comtrade_date(0), "01/01/1970,00:00:00.000000");
  EXPECT_EQ(comtrade_date(90'061'000'001), "02/01/1970,01:01:01.000001");  // 1 day 1 h 1 min 1 s 1 us
}

}  // namespace
}  // namespace nmg::results
