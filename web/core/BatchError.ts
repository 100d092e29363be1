/** Why a batch call was refused (a refused track is a TrackError). The values are the core's `kf::BatchError`. */
export enum BatchErrorCode {
  NoBatch = 101,
  NoSuchSlot = 102,
  BadCount = 103,
  SimdUnavailable = 104,
}

const MESSAGES: Record<BatchErrorCode, string> = {
  [BatchErrorCode.NoBatch]: 'the batch was disposed',
  [BatchErrorCode.NoSuchSlot]: 'no such slot in the batch',
  [BatchErrorCode.BadCount]: 'a count must be a whole number from 0 up',
  [BatchErrorCode.SimdUnavailable]: 'this build of the core has no SIMD path',
};

/** A refused batch call: `code` says why. */
export class BatchError extends Error {
  readonly code: BatchErrorCode;

  constructor(code: BatchErrorCode, detail?: string) {
    const base = MESSAGES[code] ?? `batch call refused (code ${code})`;
    super(detail ? `${base}: ${detail}` : base);
    this.name = 'BatchError';
    this.code = code;
  }
}
