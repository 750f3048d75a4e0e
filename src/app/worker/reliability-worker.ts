/// <reference lib="webworker" />
// A worker of the scoring worker's reliability pool (worker-scorers.ts): serves one autoencoder session.
import { createReliabilityModel } from '../../models/index.js';
import { type FromScorer, serveReliability, type ToScorer } from '../../models/index.js';

declare const self: DedicatedWorkerGlobalScope;

serveReliability(
  {
    post: (m: FromScorer, transfer: ArrayBuffer[] = []) => self.postMessage(m, transfer),
    listen: (on) => {
      self.onmessage = (e: MessageEvent<ToScorer>) => on(e.data);
    },
  },
  createReliabilityModel,
);
