// A worker of renderConverged: its own LakeReference; for each batch of pixels, two independent
// stratified estimates (sets A and B) of each pixel's colour at n × n samples per set.
import { parentPort, workerData } from 'node:worker_threads';
import { LakeReference, sampleSeed, stratified } from '../dist/index.js';

const { scene, gridCells, width, height } = workerData;
const reference = new LakeReference(scene, gridCells);

parentPort.on('message', ({ id, pixels, n, pass }) => {
  // per pixel: A rgb, B rgb, water at the centre (1/0)
  const out = new Float64Array(pixels.length * 7);
  pixels.forEach((pixel, k) => {
    const px = pixel % width;
    const py = Math.floor(pixel / width);
    for (let set = 0; set < 2; set++) {
      let r = 0;
      let g = 0;
      let b = 0;
      stratified(n, sampleSeed(pixel, pass, set), (dx, dy) => {
        const c = reference.sample(px + dx, py + dy, width, height).colour;
        r += c[0];
        g += c[1];
        b += c[2];
      });
      out.set([r / (n * n), g / (n * n), b / (n * n)], k * 7 + set * 3);
    }
    out[k * 7 + 6] = reference.sample(px + 0.5, py + 0.5, width, height).water ? 1 : 0;
  });
  parentPort.postMessage({ id, out }, [out.buffer]);
});
parentPort.postMessage({ ready: true });
