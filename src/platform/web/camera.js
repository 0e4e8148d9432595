// The browser camera's side of te::WebCameraSource (src/platform/web/WebCamera.cpp),
// linked with --js-library. The page (web/thirdeye.js) opens the camera and
// sets Module.teCamera = {video, track, ended, why, fresh, lastTime, jsMs,
// bitmap}; these functions only read the <video> (or the ImageBitmap the
// frame callback made of it) and upload it: no pixel passes through
// JavaScript (texImage2D takes the element or the bitmap itself).
//
// Once the track has ended (unplugged, permission revoked, stop()) no frame
// is taken: Chromium still shows a black frame then (with a frame callback,
// and readyState stays 4, currentTime goes on), which would replace the
// last picture. track.readyState is 'ended' from stop() on, before any
// 'ended' event.
mergeInto(LibraryManager.library, {
  te_camera_ended: function() {
    var cam = Module['teCamera'];
    return cam && (cam.ended || (cam.track && cam.track.readyState === 'ended')) ? 1 : 0;
  },

  te_camera_ready__deps: ['te_camera_ended'],
  te_camera_ready: function(why, whyBytes) {
    if (_te_camera_ended()) {
      stringToUTF8('the camera stopped (unplugged, or the permission was revoked)', why, whyBytes);
      return 0;
    }
    var cam = Module['teCamera'];
    if (cam && cam.video && cam.video.readyState >= 2) return 1;
    var text = cam && cam.why ? cam.why : 'no camera is open in this page';
    stringToUTF8(text, why, whyBytes);
    return 0;
  },

  // A frame not taken yet: requestVideoFrameCallback sets cam.fresh where the
  // browser has it; elsewhere a new currentTime says the same.
  te_camera_poll__deps: ['te_camera_ended'],
  te_camera_poll: function() {
    var cam = Module['teCamera'];
    if (!cam || !cam.video || cam.video.readyState < 2 || _te_camera_ended()) return 0;
    if (cam.useFrameCallback) {
      if (!cam.fresh) return 0;
      cam.fresh = false;
      return 1;
    }
    var t = cam.video.currentTime;
    if (t === cam.lastTime) return 0;
    cam.lastTime = t;
    return 1;
  },

  te_camera_upload__deps: ['te_camera_ended'],
  te_camera_upload: function(texture, width, height) {
    var cam = Module['teCamera'];
    var video = cam && cam.video;
    if (!video || video.readyState < 2 || _te_camera_ended()) return 0;
    var w = video.videoWidth, h = video.videoHeight;
    if (!w || !h) return 0;
    var t0 = performance.now();
    var gl = GLctx;
    gl.bindTexture(gl.TEXTURE_2D, GL.textures[texture]);
    // The frame callback's ImageBitmap when there is one (made bottom-up
    // already: WebGL ignores UNPACK_FLIP_Y_WEBGL for bitmaps), else the
    // element itself, flipped on upload.
    var source = cam.bitmap || video;
    cam.bitmap = null;
    if (source !== video) {
      w = source.width;
      h = source.height;
    } else {
      // Bottom-up rows, as te::Background's blit path keeps its textures.
      gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true);
    }
    var tex = GL.textures[texture];
    if (tex.teWidth === w && tex.teHeight === h) {
      gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, gl.RGBA, gl.UNSIGNED_BYTE, source);
    } else {
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE, source);
      tex.teWidth = w;
      tex.teHeight = h;
    }
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    if (source !== video) source.close();
    HEAP32[width >> 2] = w;
    HEAP32[height >> 2] = h;
    cam.uploads = (cam.uploads || 0) + 1;
    cam.jsMs = performance.now() - t0;
    return 1;
  },
});
