#!/usr/bin/env bash
# Runs a viewer test with an X display: the current one, or a fresh Xvfb when there is none
# (VTK always renders through X here; QT_QPA_PLATFORM=offscreen crashes QOpenGLWidget).
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  exec xvfb-run -a -s '-screen 0 1280x1024x24 -noreset' "$@"
fi
exec "$@"
