// What the exhibit uses of the study's response store (web/src/study/response-store.js, not typed yet): the stored
// trial rows (web/src/study/trial-row.js's columns, the exhibit's from exhibit-answer-row.js) and the two calls.
export type StoredTrialRow = { session_id: string; chose_keypose: boolean; [column: string]: unknown };

export interface ExhibitResponseStore {
  saveTrial(row: object): Promise<unknown>;
  trials(studyId: string): Promise<StoredTrialRow[]>;
}
