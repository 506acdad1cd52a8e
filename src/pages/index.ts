import '../styles/page.ts';
