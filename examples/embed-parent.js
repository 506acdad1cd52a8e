// The parent side of the Vibration Lab embed API: a worked example (and the browser tests' LMS fixture).
// It must be served over http(s): a page opened from disk has the opaque origin "null", and the demo never
// answers such a parent.
(function () {
  const q = new URLSearchParams(location.search);
  const src = q.get('src') || 'https://example.org/vibration-lab/free.html?embed=1';
  const frame = document.createElement('iframe');
  // Only the attributes LMS editors keep.
  frame.src = src;
  frame.title = 'Vibration Lab: Free vibration';
  frame.width = q.get('w') || '960';
  frame.height = q.get('h') || '720';
  frame.loading = 'lazy';
  frame.setAttribute('allow', q.get('allow') ?? 'fullscreen');
  if (q.get('allow') !== '') frame.setAttribute('allowfullscreen', '');
  document.getElementById('frame-holder').append(frame);
  const demoOrigin = new URL(src, location.href).origin;
  const log = document.getElementById('log');
  window.replies = [];
  window.heights = [];
  window.addEventListener('message', (e) => {
    if (e.origin !== demoOrigin || e.source !== frame.contentWindow) return; // trust only the demo
    if (e.data && e.data.type === 'vibrationlab:height') { window.heights.push(e.data.height); return; }
    window.replies.push(e.data);
    log.textContent = JSON.stringify(e.data, null, 1).slice(0, 2000) + '\n' + log.textContent.slice(0, 4000);
  });
  let n = 0;
  const send = (msg) => frame.contentWindow.postMessage({ ...msg, id: ++n }, demoOrigin);
  window.sendToDemo = send;
  document.getElementById('set-k').onclick = () => send({ type: 'vibrationlab:set', params: { k: 400 } });
  document.getElementById('play').onclick = () => send({ type: 'vibrationlab:play' });
  document.getElementById('pause').onclick = () => send({ type: 'vibrationlab:pause' });
  document.getElementById('get').onclick = () => send({ type: 'vibrationlab:get' });
})();
