// Turns the page's camera frames (WebCodecs VideoFrames, transferred here by
// apps/web/site/thirdeye.js) into bottom-up ImageBitmaps off the page's
// thread, and hands them back: on SwiftShader taking the bitmap on the page
// cost it 1.2-1.6 ms a 1280x720 frame (docs/web.md).
// The page sends frames only once this arrives: a frame sent to a worker
// that never loaded would never be closed.
self.postMessage('ready');
self.onmessage = async (e) => {
  const frame = e.data;
  try {
    const bitmap = await createImageBitmap(frame, { imageOrientation: 'flipY' });
    self.postMessage(bitmap, [bitmap]);
  } catch (err) {
    self.postMessage({ error: String(err) });
  } finally {
    frame.close();
  }
};
