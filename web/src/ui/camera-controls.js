// Two small camera controls on the 3D view: "Follow" (a toggle: the camera keeps the selected dancer's hips
// in the middle of the view) and "Fit everyone" (frames every performer over the whole take once). Both start
// off, so the view opens as it always did.
import { localize } from '../i18n/i18n.js';

/**
 * @param {HTMLElement} stageSection the stage's section (the controls sit in its bottom right corner)
 * @param {{following: boolean, setFollow: (on: boolean) => void, fitEveryone: () => void}} stage the stage view
 */
export function mountCameraControls(stageSection, stage) {
  const group = document.createElement('div');
  group.className = 'camera-controls';
  group.setAttribute('role', 'group');
  localize(group, { ariaLabel: 'learn:camera.label' });
  const follow = localize(document.createElement('button'), { text: 'learn:camera.follow', title: 'learn:camera.followTitle' });
  follow.type = 'button';
  follow.id = 'camera-follow';
  follow.setAttribute('aria-pressed', 'false');
  const fit = localize(document.createElement('button'), { text: 'learn:camera.fit', title: 'learn:camera.fitTitle' });
  fit.type = 'button';
  fit.id = 'camera-fit';
  const showFollowing = () => follow.setAttribute('aria-pressed', String(stage.following));
  follow.addEventListener('click', () => {
    stage.setFollow(!stage.following);
    showFollowing();
  });
  fit.addEventListener('click', () => {
    stage.fitEveryone();  // a fixed framing: following stops
    showFollowing();
  });
  group.append(follow, fit);
  stageSection.append(group);
  return group;
}
