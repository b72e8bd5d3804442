/** The notice bar: messages as text (never HTML), dismissable. */
export class Notice {
  private readonly text = document.createElement('span');
  /** The messages shown last (for tests). */
  last: string[] = [];

  constructor(private readonly root: HTMLElement) {
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'notice-close';
    close.textContent = '×';
    close.setAttribute('aria-label', 'Dismiss');
    close.addEventListener('click', () => { root.hidden = true; });
    root.append(this.text, close);
  }

  show(messages: readonly string[]): void {
    if (messages.length === 0) return;
    this.last = [...messages];
    this.text.textContent = messages.join('\n');
    this.root.hidden = false;
  }
}
