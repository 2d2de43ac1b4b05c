#include "bench/faults/fault_report.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace placegraph::bench {
namespace {

std::string Format(const char* format, auto... args) {
  std::string text(static_cast<size_t>(std::snprintf(nullptr, 0, format, args...)), '\0');
  std::snprintf(text.data(), text.size() + 1, format, args...);
  return text;
}

std::string Describe(const ScenarioOptions& o) {
  switch (o.fault) {
    case Fault::kNone: return Format("no fault for %.0f s", o.fault_s);
    case Fault::kUdpLoss: return Format("%d %% of UDP datagrams dropped for %.0f s and until the last ack", o.loss_percent, o.fault_s);
    case Fault::kLinkCut: return Format("the link down for %.0f s", o.fault_s);
    case Fault::kKillRestart: return Format("placegraphd killed -9 and restarted every %.0f s for %.0f s", o.kill_period_s, o.fault_s);
    case Fault::kDaemonDown: return Format("placegraphd killed -9 and down for %.0f s", o.fault_s);
  }
  return "";
}

double PeakRss(const ScenarioResult& r) {
  double peak = 0;
  for (const RssSample& s : r.rss) peak = std::max(peak, s.mib);
  return peak;
}

// a / b, or -1 ("n/a") without a baseline figure.
double Ratio(double a, double b) { return b > 0 && a >= 0 ? a / b : -1; }

std::string RatioText(double ratio) { return ratio < 0 ? "n/a" : Format("%.2f", ratio); }

}  // namespace

std::string FormatScenario(const ScenarioResult& r, const ScenarioResult* baseline) {
  const ScenarioOptions& o = r.options;
  std::string text = Format("  %s: %d robots x %.1f Hz, %s%s\n", o.name.c_str(), o.robots, o.rate_hz,
                            Describe(o).c_str(),
                            r.dropped_datagrams ? Format(" (nftables dropped %llu datagrams)",
                                                         static_cast<unsigned long long>(r.dropped_datagrams)).c_str() : "");
  text += Format("    keyframes sent %llu, acknowledged %llu, stored %llu (duplicates %llu, acknowledged but lost %llu); "
                 "integrity %s; SIGTERM exit %d; %s\n",
                 static_cast<unsigned long long>(r.sent), static_cast<unsigned long long>(r.acked),
                 static_cast<unsigned long long>(r.stored), static_cast<unsigned long long>(r.duplicates),
                 static_cast<unsigned long long>(r.acked_lost), r.integrity.c_str(), r.stop_code.value_or(-1),
                 r.Passed() ? "PASS" : "FAIL");
  const double base_rate = baseline ? baseline->fault_rate : -1;
  text += Format("    ingest %.1f keyframes/s acknowledged during the fault (%s of baseline), %.1f/s stored overall; "
                 "%s; %llu writes refused and retried, the longest write held a robot %.0f ms\n",
                 r.fault_rate, RatioText(Ratio(r.fault_rate, base_rate)).c_str(), r.overall_rate,
                 r.all_acked ? Format("last ack %.1f s after publishing stopped", r.drain_s).c_str()
                             : "NOT all acknowledged in time",
                 static_cast<unsigned long long>(r.write_failures), r.longest_write_ms);
  const double cold = baseline ? baseline->start_first_ack_ms : -1;
  for (size_t i = 0; i < r.restarts.size(); ++i) {
    const Restart& k = r.restarts[i];
    text += Format("    restart %zu at %.1f s: integrity %s, %llu acknowledged at the kill, %llu of them lost, %llu twice, %llu sent while down; "
                   "first ack %.0f ms after launch (%s of the baseline's cold start), caught up in %.0f ms\n",
                   i + 1, k.at_s, k.integrity.c_str(), static_cast<unsigned long long>(k.acked_at_kill),
                   static_cast<unsigned long long>(k.acked_lost), static_cast<unsigned long long>(k.duplicates),
                   static_cast<unsigned long long>(k.sent_while_down), k.first_ack_ms, RatioText(Ratio(k.first_ack_ms, cold)).c_str(), k.caught_up_ms);
  }
  std::string series;
  for (size_t i = 0; i < r.rss.size(); i += 10) series += Format(" %.0fs:%.0f", r.rss[i].t_s, r.rss[i].mib);
  text += Format("    placegraphd RSS MiB every 10 s:%s; peak %.0f MiB (%s of baseline's peak)\n", series.c_str(),
                 PeakRss(r), RatioText(Ratio(PeakRss(r), baseline ? PeakRss(*baseline) : -1)).c_str());
  return text;
}

std::string ScenarioJson(const ScenarioResult& r, const ScenarioResult* baseline) {
  std::string restarts;
  const double cold = baseline ? baseline->start_first_ack_ms : -1;
  for (const Restart& k : r.restarts) {
    restarts += Format("%s{\"at_s\":%.1f,\"integrity\":\"%s\",\"acked_at_kill\":%llu,\"acked_lost\":%llu,"
                       "\"duplicates\":%llu,\"sent_while_down\":%llu,\"first_ack_ms\":%.0f,\"first_ack_vs_cold_start\":%.2f,\"caught_up_ms\":%.0f}",
                       restarts.empty() ? "" : ",", k.at_s, k.integrity == "ok" ? "ok" : "not ok",
                       static_cast<unsigned long long>(k.acked_at_kill), static_cast<unsigned long long>(k.acked_lost),
                       static_cast<unsigned long long>(k.duplicates), static_cast<unsigned long long>(k.sent_while_down),
                       k.first_ack_ms, Ratio(k.first_ack_ms, cold),
                       k.caught_up_ms);
  }
  std::string rss;
  for (size_t i = 0; i < r.rss.size(); i += 5) rss += Format("%s[%.0f,%.1f]", rss.empty() ? "" : ",", r.rss[i].t_s, r.rss[i].mib);
  return Format("{\"scenario\":\"%s\",\"robots\":%d,\"rate_hz\":%.1f,\"fault_s\":%.0f,\"sent\":%llu,\"acked\":%llu,"
                "\"stored\":%llu,\"duplicates\":%llu,\"acked_lost\":%llu,\"integrity\":\"%s\",\"all_acked\":%s,"
                "\"fault_rate\":%.1f,\"fault_rate_vs_baseline\":%.2f,\"overall_rate\":%.1f,\"drain_s\":%.1f,"
                "\"write_failures\":%llu,\"longest_write_ms\":%.0f,\"dropped_datagrams\":%llu,\"rss_peak_mib\":%.1f,"
                "\"rss_peak_vs_baseline\":%.2f,\"passed\":%s,",
                r.options.name.c_str(), r.options.robots, r.options.rate_hz, r.options.fault_s,
                static_cast<unsigned long long>(r.sent), static_cast<unsigned long long>(r.acked),
                static_cast<unsigned long long>(r.stored), static_cast<unsigned long long>(r.duplicates),
                static_cast<unsigned long long>(r.acked_lost), r.integrity == "ok" ? "ok" : "not ok",
                r.all_acked ? "true" : "false", r.fault_rate, Ratio(r.fault_rate, baseline ? baseline->fault_rate : -1),
                r.overall_rate, r.drain_s, static_cast<unsigned long long>(r.write_failures), r.longest_write_ms,
                static_cast<unsigned long long>(r.dropped_datagrams), PeakRss(r),
                Ratio(PeakRss(r), baseline ? PeakRss(*baseline) : -1), r.Passed() ? "true" : "false") +
         "\"restarts\":[" + restarts + "],\"rss_mib_every_5s\":[" + rss + "]}";
}

}  // namespace placegraph::bench
