#!/bin/sh
# Runs its arguments as a command on the Vulkan driver that VK_ICD_FILENAMES names; when that ICD file
# is not installed, says so and exits 77, which ctest reports as skipped (SKIP_RETURN_CODE).
if [ ! -f "$VK_ICD_FILENAMES" ]; then
  echo "SKIPPED: the Vulkan ICD $VK_ICD_FILENAMES is not installed (SwiftShader: Debian package chromium-common)"
  exit 77
fi
exec "$@"
