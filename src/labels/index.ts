// The public surface of src/labels: what the rest of the tree imports from it.
export { eafNotes } from './eaf-notes.js';
export { LABEL_MIME, readLabels, writeLabels } from './formats.js';
export type { LabelFormat } from './formats.js';
export { freeName, keptFile, planImport } from './import-merge.js';
export { LabelEditor } from './label-editor.js';
export type { Brush } from './label-editor.js';
export {
  emptyLabelFile,
  frameMask,
  parseLabelFile,
  partMask,
  serializeLabelFile,
  validateLabelFile,
} from './label-file.js';
export type { LabelFile, LabelSegment } from './label-file.js';
export { evalTarget, othersOf, shippedName } from './label-sources.js';
export type { NamedLabels } from './label-sources.js';
export { edgeFrom, setNoteAt, togglePartAt } from './playhead-edit.js';
export { dragEdge } from './range-drag.js';
export type { Edge } from './range-drag.js';
export { SaveQueue } from './save-queue.js';
export type { SaveState } from './save-queue.js';
