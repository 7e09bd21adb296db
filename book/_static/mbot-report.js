// The reproduction report: show the claims of one status only (the buttons of
// div.mbot-filter), and hide the tables left without a claim shown.
document.addEventListener("DOMContentLoaded", () => {
  const filter = document.querySelector("div.mbot-filter");
  if (!filter) return;
  const rows = [...document.querySelectorAll("table.mbot-ledger tbody tr")];
  filter.addEventListener("click", (event) => {
    const button = event.target.closest("button");
    if (!button) return;
    const status = button.dataset.status;
    filter.querySelectorAll("button").forEach(b => b.setAttribute("aria-pressed", String(b === button)));
    for (const row of rows) {
      const mark = row.querySelector(".mbot-status");
      row.classList.toggle("mbot-hidden", status !== "all" && !!mark && mark.dataset.status !== status);
    }
    document.querySelectorAll("table.mbot-ledger").forEach(table => {
      table.hidden = table.querySelectorAll("tbody tr:not(.mbot-hidden)").length === 0;
    });
  });
});
