// The exhibit's stored trial rows (web/src/study/trial-row.js's columns, the exhibit's from exhibit-answer-row.js):
// the study's response store keeps rows loosely typed (study-types.d.ts), the exhibit reads these two columns.
export type StoredTrialRow = { session_id: string; chose_keypose: boolean; [column: string]: unknown };
