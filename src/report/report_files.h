// The files of a world's output folder (SPEC section 5): runs.csv,
// timings.csv, summary.md, summary.json, and the console summary.
#pragma once

#include <string>
#include <vector>

#include "dynav/atomic_file.h"
#include "dynav/run_record.h"
#include "report/summary.h"
#include "dynav/world_def.h"

namespace dynav {

// The paper-style table in summary.md lists at most this many runs.
constexpr int kPaperTableMaxRows = 100;

// Sorts by (planner, run), then world, the order of every report file.
void SortRecords(std::vector<RunRecord>* records);

// The counter columns of runs.csv for records: every counter any of them
// has (RunRecord::counters), each once, by name, then kRunsCsvMotionColumns
// when any of them has_motion.
std::vector<std::string> CounterColumns(const std::vector<RunRecord>& records);

// runs.csv: header world,planner,run,seed,outcome,crashed,iterations,moves,
// ticks,distance,min_clearance,crash_time, a column per counter of
// CounterColumns(records) (a record without it writes 0; a motion column
// writes the record's value), then
// hit,spl,ticks_to_goal; rows sorted (the records may come in any order);
// floats with %.10g, infinity as inf. Identical records give identical bytes.
std::string FormatRunsCsv(const std::vector<RunRecord>& records);
// The same with the given counter columns (a journal's, fixed by its world).
std::string FormatRunsCsv(const std::vector<RunRecord>& records, const std::vector<std::string>& counter_columns);

// Reads runs.csv text back, with the counter columns its header names (each
// record gets every one); file_name is used in messages. Malformed rows,
// inconsistent crashed/outcome and duplicate (world, planner, run) throw
// InputError at file:line:column. Timings are left at 0.
std::vector<RunRecord> ParseRunsCsv(const std::string& text, const std::string& file_name);

// A record as runs.csv stores it: what ParseRunsCsv reads back from
// FormatRunsCsv for it, without the text. Its floats are rounded to
// runs.csv's 10 significant digits (RoundG10); planning times, which
// runs.csv does not hold, are kept. Summaries are computed from records in
// this form, so that a merge or a resume, which only has the files, writes
// the same bytes as the run itself.
RunRecord AsStoredInRunsCsv(const RunRecord& record);
// Every record AsStoredInRunsCsv, sorted like runs.csv.
std::vector<RunRecord> AsStoredInRunsCsv(const std::vector<RunRecord>& records);

// timings.csv: planner,run,plan_us_mean,plan_us_max, sorted like runs.csv.
// Wall-clock figures differ between runs, so they stay out of runs.csv.
std::string FormatTimingsCsv(const std::vector<RunRecord>& records);

// Reads timings.csv text into the matching (planner, run) of records; a row
// with no matching record is an InputError.
void ParseTimingsCsv(const std::string& text, const std::string& file_name,
                     std::vector<RunRecord>* records);

// summary.md: statistics per planner, McNemar lines, paper vs dynav (when the
// world has a reference) and the paper-style table of the first
// kPaperTableMaxRows runs with MEAN/AVERAGE over all runs.
std::string FormatSummaryMarkdown(const WorldDef& world, const WorldSummary& summary,
                                  const std::vector<RunRecord>& records);

// The runs in the paper's table layout: Simulation_No, then P_Iterations,
// P_Distance, P_Crashed per planner, for the first max_rows runs, and a last
// row MEAN/AVERAGE over all of records (with a note when rows were cut).
std::string FormatPaperStyleTable(const WorldSummary& summary, const std::vector<RunRecord>& records,
                                  int max_rows);

// summary.json: the same statistics as summary.md, deterministic.
std::string FormatSummaryJson(const WorldDef& world, const WorldSummary& summary);

// A few lines per world for the console.
std::string FormatSummaryText(const WorldDef& world, const WorldSummary& summary);

// The one warning line for a batch's invalid runs (docs/MODEL.md, "Invalid
// commands"): how many, and the message of the first by run, then planner.
// Empty when no run ended invalid.
std::string FormatInvalidRunsWarning(const WorldDef& world, const std::vector<RunRecord>& records);

// Everything `dynav run` and `dynav merge` write for one world: runs.csv,
// timings.csv, summary.md, summary.json. The summaries are computed from the
// records as runs.csv stores them, so a merge of shards reproduces an
// unsharded run byte for byte.
std::vector<NamedFile> FormatWorldReport(const WorldDef& world,
                                         const std::vector<RunRecord>& records);

// Joins the records of shards; shard_names (when given, one per shard) name
// them in messages. The same (world, planner, run) in two shards is an
// InputError. The result is sorted like runs.csv.
std::vector<RunRecord> MergeRecords(const std::vector<std::vector<RunRecord>>& shards,
                                    const std::vector<std::string>& shard_names = {});

}  // namespace dynav
