// The header's view tabs: one view of the workspace shows at a time (the transport and timeline stay); the view
// shown is remembered in the URL hash (#view=lowdim) so a link or a reload opens it again.
/**
 * @param {Iterable<HTMLElement>} buttons each with data-view
 * @param {Record<string, {elements: HTMLElement[], setVisible?: (visible: boolean) => void}>} views
 */
export function mountViewTabs(buttons, views) {
  const show = (/** @type {string} */ name) => {
    if (!views[name]) name = 'studio';
    for (const b of buttons) b.setAttribute('aria-pressed', String(b.dataset.view === name));
    for (const [view, { elements, setVisible }] of Object.entries(views)) {
      for (const e of elements) e.hidden = view !== name;
      setVisible?.(view === name);
    }
    const hash = name === 'studio' ? '' : `#view=${name}`;
    if (location.hash !== hash) history.replaceState(null, '', hash || location.pathname + location.search);
  };
  for (const b of buttons) b.addEventListener('click', () => show(b.dataset.view ?? 'studio'));
  show(new URLSearchParams(location.hash.slice(1)).get('view') ?? 'studio');
  return { show };
}
