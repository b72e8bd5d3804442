/** The notice bar: messages as text (never HTML), dismissable, with optional action buttons. */
export interface NoticeAction {
  /** The button's text. */
  label: string;
  run: () => void;
}

export class Notice {
  private readonly text = document.createElement('span');
  private readonly actions = document.createElement('div');
  /** The messages shown last (for tests). */
  last: string[] = [];

  constructor(private readonly root: HTMLElement) {
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'notice-close';
    close.textContent = '×';
    close.setAttribute('aria-label', 'Dismiss');
    close.addEventListener('click', () => {
      root.hidden = true;
    });
    this.actions.className = 'notice-actions';
    this.actions.hidden = true;
    root.append(this.text, this.actions, close);
  }

  /** Show the messages; `actions` become buttons beside them (until the next show). */
  show(messages: readonly string[], actions: readonly NoticeAction[] = []): void {
    if (messages.length === 0) return;
    this.last = [...messages];
    this.text.textContent = messages.join('\n');
    this.actions.replaceChildren(
      ...actions.map((a) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.textContent = a.label;
        b.addEventListener('click', a.run);
        return b;
      }),
    );
    this.actions.hidden = actions.length === 0;
    this.root.hidden = false;
  }
}
