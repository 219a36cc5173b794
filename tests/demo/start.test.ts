import { spawn } from 'node:child_process';

// `npm start` is `npm run build` and then this dev server; it must print its 127.0.0.1 URL and serve the page.
it('the demo dev server listens on 127.0.0.1, prints its URL and serves the page', async () => {
  const server = spawn(process.execPath, ['node_modules/vite/bin/vite.js', '--config', 'examples/demo/vite.config.ts', '--port', '5199', '--clearScreen', 'false'], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  try {
    const url = await new Promise<string>((resolve, reject) => {
      let output = '';
      const timer = setTimeout(() => reject(new Error(`no URL printed within 30 s:\n${output}`)), 30_000);
      const onData = (chunk: Buffer): void => {
        output += chunk.toString();
        // strip colour codes, then look for the Local: line
        const match = /Local:\s+(http:\/\/127\.0\.0\.1:\d+\/)/.exec(output.replace(/\x1b\[[0-9;]*m/g, ''));
        if (match) {
          clearTimeout(timer);
          resolve(match[1]!);
        }
      };
      server.stdout.on('data', onData);
      server.stderr.on('data', onData);
      server.on('exit', (code) => reject(new Error(`vite exited with ${code}:\n${output}`)));
    });
    const response = await fetch(url);
    expect(response.status).toBe(200);
    expect(await response.text()).toContain('<title>Shoal');
  } finally {
    server.kill('SIGTERM');
  }
}, 60_000);
