/**
 * class/join.html: the address a class's QR code opens. The form itself needs no script (it
 * opens the lessons index with ?class=&name=, where the class client joins); this fills in the
 * code from the address and puts the cursor in the name.
 */
import './teacher.css';

const code = new URLSearchParams(location.search).get('class') ?? '';
const codeInput = document.getElementById('class') as HTMLInputElement;
if (/^[2-9A-Za-z]{6}$/.test(code)) {
  codeInput.value = code.toUpperCase();
  document.getElementById('name')?.focus();
} else codeInput.focus();
document.getElementById('join')?.addEventListener('submit', () => {
  codeInput.value = codeInput.value.trim().toUpperCase();
});
