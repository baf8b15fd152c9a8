// One colour per performer, distinguishable on the dark stage and in the lists.
const palette = ['#4fb3ff', '#ff9f43', '#5fd38d', '#e56bff', '#ffd84d', '#ff6b81', '#48e5d8', '#b0b8ff',
  '#c7f464', '#ff8fd0', '#9ad0ff', '#f7b267'];

/** @param {number} index */
export function performerColor(index) {
  return palette[index % palette.length];
}
