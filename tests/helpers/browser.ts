// Browser tests use the kit's own Chromium launcher and loopback server.
export { launchChromium, serveStatic as serveFolder } from '@shoal/testkit';
