// Times the rbot_core workloads compiled to wasm (wasm-bindgen --target nodejs output in the
// directory given as the first argument). For each workload: build its inputs, calibrate the
// iteration count (doubling from 1) so one sample takes at least 25 ms (this also warms up the JIT),
// then take 15 samples and print the median time per call as `wasm <name> <ns>`. Called by
// `cargo xtask bench`.
'use strict';
const path = require('node:path');
const { performance } = require('node:perf_hooks');

const dir = process.argv[2];
if (!dir) {
  console.error('usage: node bench.cjs <wasm-bindgen output dir>');
  process.exit(2);
}
const pkg = require(path.resolve(dir, 'rbot_bench_wasm.js'));

function time(index, iterations) {
  const start = performance.now();
  pkg.run_workload(index, iterations);
  return performance.now() - start;
}

for (let index = 0; index < pkg.workload_count(); index++) {
  pkg.prepare_workload(index);
  let iterations = 1;
  while (time(index, iterations) < 25) iterations *= 2;
  time(index, iterations);
  const samples = [];
  for (let s = 0; s < 15; s++) samples.push((time(index, iterations) * 1e6) / iterations);
  samples.sort((a, b) => a - b);
  console.log(`wasm ${pkg.workload_name(index)} ${samples[7].toFixed(2)}`);
}
