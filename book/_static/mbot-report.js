// The reproduction report: show the claims of one status and one kind of evidence only (the
// buttons of each div.mbot-filter), and hide the tables left without a claim shown.
document.addEventListener("DOMContentLoaded", () => {
  const filters = [...document.querySelectorAll("div.mbot-filter")];
  if (!filters.length) return;
  const rows = [...document.querySelectorAll("table.mbot-ledger tbody tr")];
  const chosen = {};
  const apply = () => {
    for (const row of rows) {
      const mark = row.querySelector(".mbot-status");
      const shown = !mark || Object.entries(chosen).every(
        ([field, value]) => value === "all" || mark.dataset[field] === value);
      row.classList.toggle("mbot-hidden", !shown);
    }
    document.querySelectorAll("table.mbot-ledger").forEach(table => {
      table.hidden = table.querySelectorAll("tbody tr:not(.mbot-hidden)").length === 0;
    });
  };
  for (const filter of filters) {
    const field = filter.dataset.field;
    chosen[field] = "all";
    filter.addEventListener("click", (event) => {
      const button = event.target.closest("button");
      if (!button) return;
      chosen[field] = button.dataset[field];
      filter.querySelectorAll("button").forEach(
        b => b.setAttribute("aria-pressed", String(b === button)));
      apply();
    });
  }
});
