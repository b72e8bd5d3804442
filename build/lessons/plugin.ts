/**
 * A Vite plugin that makes every lessons/*.md a page of the multi-page build: in `vite build`
 * the pages are extra HTML inputs (virtual modules rendered by the lesson compiler), and in
 * `vite dev` a middleware renders them on request and the browser reloads when a lesson is
 * saved. A lesson error fails the build with file:line, and shows in the dev page as text.
 */
import { resolve } from 'node:path';
import type { Plugin, ViteDevServer } from 'vite';
import { LESSONS_DIR, buildLessonPages, compileLessons, lessonsMenu } from './site.ts';

export function lessonsPlugin(): Plugin {
  let root = process.cwd();
  let pages = new Map<string, string>();
  const abs = (p: string) => resolve(root, p);
  const load = () => {
    pages = buildLessonPages(root);
    return pages;
  };
  return {
    name: 'ik-lessons',
    config(config, { command }) {
      root = resolve(config.root ?? process.cwd());
      // `vite build` stops at a broken lesson; `vite dev` (and Vitest, which serves) starts anyway
      // and shows the lesson's error on its page, so that one broken lesson does not stop the
      // dev server or every unit test: the lessons' own tests report it
      if (command === 'build') load();
      else
        try {
          load();
        } catch {
          pages = new Map();
        }
      // the playground and the character page, the live class's teacher dashboard and join
      // page (class/: served by the class server, README "Live class sessions"), then the lessons
      const input: Record<string, string> = {
        main: abs('index.html'),
        character: abs('character.html'),
        'class-teacher': abs('class/teacher.html'),
        'class-join': abs('class/join.html'),
      };
      for (const p of pages.keys()) input[p.replace(/\.html$/, '').replace(/[/]/g, '-')] = abs(p);
      return { build: { rollupOptions: { input } } };
    },
    // the playground's header lists every lesson (index.html has a placeholder for it)
    transformIndexHtml: {
      order: 'pre',
      handler(html, ctx) {
        if (
          !ctx.filename.endsWith(`${root}/index.html`) &&
          ctx.path !== '/index.html' &&
          ctx.path !== '/'
        )
          return html;
        return html.replace(
          '<!-- lessons-menu -->',
          lessonsMenu(compileLessons(abs(LESSONS_DIR), root)),
        );
      },
    },
    resolveId(id) {
      for (const p of pages.keys()) if (id === abs(p)) return id;
      return null;
    },
    load(id) {
      for (const [p, html] of pages) if (id === abs(p)) return html;
      return null;
    },
    configureServer(server: ViteDevServer) {
      server.watcher.add(abs(LESSONS_DIR));
      server.watcher.on('change', (f) => {
        if (f.startsWith(abs(LESSONS_DIR)) && f.endsWith('.md'))
          server.ws.send({ type: 'full-reload' });
      });
      server.middlewares.use(async (req, res, next) => {
        const url = (req.url ?? '').split('?')[0];
        const m = /^\/lessons\/?(?:([a-z0-9-]+)\.html)?$/.exec(url);
        if (!m) return next();
        const key = `${LESSONS_DIR}/${m[1] ?? 'index'}.html`;
        let html: string | undefined;
        try {
          html = load().get(key);
        } catch (e) {
          res.statusCode = 500;
          res.setHeader('Content-Type', 'text/plain; charset=utf-8');
          res.end(
            `The lesson could not be built:\n\n${(e as Error).message}\n\nFix the lesson and save: this page reloads.`,
          );
          return;
        }
        if (html === undefined) return next();
        res.setHeader('Content-Type', 'text/html; charset=utf-8');
        res.end(await server.transformIndexHtml(req.url ?? url, html));
      });
    },
  };
}
