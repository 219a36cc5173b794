// Prints one plain closing line, "tests: N passed, N failed, N skipped", as the very last line of
// the run, so CI logs can read it whatever the runner (jest's own summary has no "failed" count
// when nothing failed). Printed at exit, after jest's summary; stdout is synchronous for files and
// pipes on Linux, so the line is not lost.
class SummaryReporter {
  onRunComplete(_contexts, results) {
    const skipped = results.numPendingTests + results.numTodoTests;
    const line = `tests: ${results.numPassedTests} passed, ${results.numFailedTests} failed, ${skipped} skipped\n`;
    process.once('exit', () => process.stdout.write(line));
  }
}
module.exports = SummaryReporter;
