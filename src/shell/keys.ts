/** Page keyboard shortcuts: Space toggles play unless a control that uses Space has the focus. */
export function installKeys(togglePlay: () => void): void {
  document.addEventListener('keydown', (e) => {
    if (e.key !== ' ' || e.ctrlKey || e.altKey || e.metaKey) return;
    const el = e.target as HTMLElement | null;
    const tag = el?.tagName ?? '';
    if (['INPUT', 'SELECT', 'TEXTAREA', 'BUTTON', 'SUMMARY', 'A'].includes(tag) && !(el as HTMLInputElement).matches('input[type="range"]')) return;
    e.preventDefault();
    togglePlay();
  });
}
