import { defineConfig } from '@playwright/test';

// PORT lets two checkouts run their e2e side by side (each serves its own build).
const port = Number(process.env.PORT || 8080);
const origin = `http://127.0.0.1:${port}`;

// Debian's Chromium (Playwright cannot download browsers here); background networking off so that
// Chromium itself makes no request outside the machine (TOOLCHAIN.md).
export default defineConfig({
  testDir: 'e2e',
  timeout: 90_000,
  expect: { timeout: 20_000 },
  workers: 1,
  reporter: [['list']],
  use: {
    baseURL: origin,
    viewport: { width: 1280, height: 800 },
    launchOptions: {
      executablePath: '/usr/bin/chromium',
      args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
        '--disable-sync', '--no-first-run', '--disable-quic', '--autoplay-policy=no-user-gesture-required',
        '--use-fake-ui-for-media-stream', '--mute-audio'],
    },
  },
  webServer: {
    command: `npx vite preview --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
    url: origin,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
