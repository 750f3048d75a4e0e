// A worker thread of the CLI's reliability pool (thread-scorers.ts): serves one autoencoder session.
import { parentPort } from 'node:worker_threads';
import { createReliabilityModel } from '../load.js';
import type { FromScorer, ToScorer } from '../reliability-protocol.js';
import { serveReliability } from '../reliability-service.js';

const port = parentPort;
if (!port) throw new Error('reliability-thread.ts runs as a worker thread only');
serveReliability(
  {
    post: (m: FromScorer, transfer?: ArrayBuffer[]) => port.postMessage(m, transfer),
    listen: (on) => port.on('message', (m: ToScorer) => on(m)),
  },
  createReliabilityModel,
);
